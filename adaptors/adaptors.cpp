// rebay_adaptors: the only library that includes third-party headers other than Eigen.
// This translation unit keeps the library non-empty; the adaptors live in the subfolders.
namespace rebay::adaptors {
int library_marker() { return 0; }
}  // namespace rebay::adaptors
