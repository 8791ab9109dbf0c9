// Atomic output files: every writer in rebay writes to a temporary file in the destination's
// directory and renames it onto the final name only when writing succeeded. A reader (ParaView, a
// solver, a later cycle) therefore never sees a half-written file under a final name, whether the
// writer throws, the disk fills up or the run is interrupted.
//
//   atomic_write(path, [&](const std::filesystem::path& tmp) { vtk_writer->SetFileName(tmp); ... });
//   atomic_write_stream(path, [&](std::ostream& out) { out << ...; });
//
//   AtomicFile file(path);          // for writers that need more control
//   std::ofstream out(file.temp_path(), std::ios::binary); ...; out.close();
//   file.commit();                  // renames; the destructor removes the temporary if not committed
//
// The temporary is named ".<stem>.tmp<unique><extension>" next to the destination (same file system,
// so the rename is atomic; the extension is kept for libraries that look at it). On failure it is
// removed and the error propagates; an existing file under the final name is left untouched.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>

namespace rebay {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path destination);
  ~AtomicFile();  // removes the temporary unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& destination() const { return destination_; }
  const std::filesystem::path& temp_path() const { return temp_; }

  // Renames the temporary onto the destination (replacing it). Throws rebay::Error if the temporary
  // does not exist or the rename fails (then the temporary is removed).
  void commit();
  bool committed() const { return committed_; }

 private:
  std::filesystem::path destination_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

// Calls write(tmp) and renames tmp onto path if it returns normally; removes tmp if it throws.
void atomic_write(const std::filesystem::path& path,
                  const std::function<void(const std::filesystem::path& tmp)>& write);

// Opens the temporary as a binary std::ofstream, calls write(out), checks the stream after flushing
// and closing (a full disk is an error, not a short file), then renames.
void atomic_write_stream(const std::filesystem::path& path,
                         const std::function<void(std::ostream& out)>& write);

}  // namespace rebay
