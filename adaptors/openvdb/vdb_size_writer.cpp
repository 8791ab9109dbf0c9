#include "openvdb/vdb_size_writer.hpp"

#include <algorithm>
#include <cmath>

#include <openvdb/openvdb.h>
#include <openvdb/tools/Prune.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "openvdb/vdb_size_field.hpp"

namespace rebay {

VdbSizeGridStats write_distance_size_vdb(const std::filesystem::path& file,
                                         std::span<const BoundaryPolyline> curves,
                                         std::span<const std::string> markers,
                                         const DistanceSizeLaw& law,
                                         const VdbSizeGridOptions& options) {
  ensure_openvdb_initialized();
  law.check();
  REBAY_CHECK(std::isfinite(law.hmax),
              "a size grid needs a finite hmax (it is the value outside the grid's active voxels)");
  const double voxel = options.voxel_size > 0.0 ? options.voxel_size : 0.5 * law.h0;
  REBAY_CHECK(std::isfinite(voxel), "the voxel size must be finite, got " << voxel);
  const SegmentDistance distance(segments_of(curves, markers));

  Box2 box = options.extent ? *options.extent : bounding_box(curves);
  REBAY_CHECK(!box.empty(), "a size grid needs an extent: the curves have no points");
  box = box.padded(options.padding_voxels * voxel);
  VdbSizeGridStats stats;
  stats.voxel_size = voxel;
  stats.nx = static_cast<std::int64_t>(std::floor(box.size().x() / voxel)) + 1;
  stats.ny = static_cast<std::int64_t>(std::floor(box.size().y() / voxel)) + 1;
  REBAY_CHECK(stats.nx * stats.ny <= options.max_voxels,
              "the size grid would have " << stats.nx << " x " << stats.ny << " voxels (voxel size "
                                          << voxel << "), more than " << options.max_voxels
                                          << "; choose a larger voxel size");

  openvdb::FloatGrid::Ptr grid = openvdb::FloatGrid::create(static_cast<float>(law.hmax));
  openvdb::math::Transform::Ptr transform = openvdb::math::Transform::createLinearTransform(voxel);
  transform->postTranslate(openvdb::Vec3d(box.lo.x(), box.lo.y(), 0.0));
  grid->setTransform(transform);
  grid->setName(options.grid_name);
  grid->setGridClass(openvdb::GRID_UNKNOWN);
  grid->insertMeta("rebay_law",
                   openvdb::StringMetadata("h = min(hmax, h0 + growth * max(0, d - dmin))"));
  grid->insertMeta("rebay_h0", openvdb::DoubleMetadata(law.h0));
  grid->insertMeta("rebay_growth", openvdb::DoubleMetadata(law.growth));
  grid->insertMeta("rebay_hmax", openvdb::DoubleMetadata(law.hmax));
  grid->insertMeta("rebay_dmin", openvdb::DoubleMetadata(law.dmin));

  // Tiles of 8 x 8 voxels (one leaf node's layer): skip a tile that lies wholly beyond the
  // saturation distance, else evaluate its voxels in row order (coherent queries).
  const double saturation = law.saturation_distance();
  const double tile_radius = 8.0 * voxel * std::sqrt(2.0) * 0.5;
  openvdb::FloatGrid::Accessor accessor = grid->getAccessor();
  for (std::int64_t tj = 0; tj < stats.ny; tj += 8) {
    for (std::int64_t ti = 0; ti < stats.nx; ti += 8) {
      const Vec2 tile_centre = box.lo + voxel * Vec2(static_cast<double>(ti) + 3.5,
                                                     static_cast<double>(tj) + 3.5);
      if (distance.distance(tile_centre, saturation + tile_radius) - tile_radius >= saturation)
        continue;
      for (std::int64_t j = tj; j < std::min(tj + 8, stats.ny); ++j) {
        for (std::int64_t i = ti; i < std::min(ti + 8, stats.nx); ++i) {
          const Vec2 p = box.lo + voxel * Vec2(static_cast<double>(i), static_cast<double>(j));
          const double h = law(distance.distance(p, saturation));
          if (h >= law.hmax) continue;
          accessor.setValue(openvdb::Coord(static_cast<int>(i), static_cast<int>(j), 0),
                            static_cast<float>(h));
          ++stats.active_voxels;
        }
      }
    }
  }
  openvdb::tools::prune(grid->tree());

  atomic_write(file, [&](const std::filesystem::path& tmp) {
    try {
      openvdb::io::File out(tmp.string());
      out.write({grid});
      out.close();
    } catch (const openvdb::Exception& e) {
      REBAY_FAIL("cannot write the grid file '" << file.string() << "': " << e.what());
    }
  });
  return stats;
}

}  // namespace rebay
