// Writing a size grid for `rebay vdb CASE_DIR -o size.vdb` (issue 4):
//
//   h = min( hmax, h0 + growth * max(0, d - dmin) ),   d the distance to the chosen boundary curves,
//
// the same law as the `distance` field (size/distance.hpp), stored as an OpenVDB FloatGrid that
// users can inspect and edit in any OpenVDB tool and read back with the `openvdb` field.
//
// The grid is one voxel layer at z = 0 (index k = 0), cell-centred: voxel (i, j, 0) is the point
// lo + voxel * (i, j) of the covered box, so sampling at z = 0 with the `openvdb` field is bilinear in
// that layer. Voxels where h reaches hmax stay inactive and carry the background value hmax;
// OpenVDB's tools::prune then collapses uniform nodes. d is computed exactly per voxel centre with
// the `distance` field's SegmentDistance (so the grid and the `distance` field agree at voxel
// centres); a voxel tile farther than the saturation distance from every curve is skipped whole.
//
// Usage from the CLI (`rebay vdb`): discretise the case's boundary into BoundaryPolylines, take the
// law from the case's [size] section or the command line, then
//   write_distance_size_vdb("size.vdb", curves, {"wall"}, law, {});
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "size/distance.hpp"
#include "size/size_context.hpp"

namespace rebay {

struct VdbSizeGridOptions {
  double voxel_size = 0.0;            // 0: h0 / 2
  std::optional<Box2> extent;         // region to cover; default: the box of all curves
  double padding_voxels = 2.0;        // the covered box is the extent grown by this many voxels
  std::string grid_name = "h";
  std::int64_t max_voxels = 200'000'000;  // refuse larger grids (name a coarser voxel size)
};

struct VdbSizeGridStats {
  std::int64_t nx = 0, ny = 0;        // voxels covered along x and y
  std::int64_t active_voxels = 0;     // voxels with h < hmax
  double voxel_size = 0.0;
};

// Writes the grid to `file` atomically (a temporary renamed into place). `curves` are all boundary
// curves of the domain (they define the default extent); `markers` chooses the curves d is measured
// to (empty: all). The law needs a finite hmax (the background value). Throws rebay::Error for an
// unknown marker, a law out of range, or a grid larger than max_voxels.
VdbSizeGridStats write_distance_size_vdb(const std::filesystem::path& file,
                                         std::span<const BoundaryPolyline> curves,
                                         std::span<const std::string> markers,
                                         const DistanceSizeLaw& law,
                                         const VdbSizeGridOptions& options = {});

}  // namespace rebay
