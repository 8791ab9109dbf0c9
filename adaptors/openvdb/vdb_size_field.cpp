#include "openvdb/vdb_size_field.hpp"

#include <cmath>
#include <mutex>
#include <sstream>

#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>

#include "core/error.hpp"
#include "size/per_thread_cache.hpp"

namespace rebay {

namespace {

using Accessor = openvdb::FloatGrid::ConstAccessor;
using Sampler = openvdb::tools::GridSampler<Accessor, openvdb::tools::BoxSampler>;

// One thread's accessor and sampler (the sampler refers to the accessor, so they live together).
struct ThreadSampler {
  Accessor accessor;
  Sampler sampler;
  explicit ThreadSampler(const openvdb::FloatGrid& grid)
      : accessor(grid.getConstAccessor()), sampler(accessor, grid.transform()) {}
};

class VdbSizeField final : public SizeField {
 public:
  explicit VdbSizeField(openvdb::FloatGrid::ConstPtr grid)
      : grid_(std::move(grid)), cache_id_(new_cache_owner_id()) {}

  double size(const Vec2& x) const override {
    ThreadSampler& s = PerThreadCache<ThreadSampler>::get(
        cache_id_, [&] { return std::make_unique<ThreadSampler>(*grid_); });
    return static_cast<double>(s.sampler.wsSample(openvdb::Vec3d(x.x(), x.y(), 0.0)));
  }
  void size_batch(std::span<const Vec2> xs, std::span<double> out) const override {
    ThreadSampler& s = PerThreadCache<ThreadSampler>::get(
        cache_id_, [&] { return std::make_unique<ThreadSampler>(*grid_); });
    for (std::size_t i = 0; i < xs.size(); ++i)
      out[i] = static_cast<double>(s.sampler.wsSample(openvdb::Vec3d(xs[i].x(), xs[i].y(), 0.0)));
  }
  std::string name() const override { return "openvdb"; }

 private:
  openvdb::FloatGrid::ConstPtr grid_;
  std::uint64_t cache_id_;
};

void check_values(const openvdb::FloatGrid& grid, const std::filesystem::path& file) {
  const float background = grid.background();
  REBAY_CHECK(background > 0.0f && std::isfinite(background),
              "the grid '" << grid.getName() << "' in '" << file.string() << "' has background value "
                           << background
                           << "; it applies outside the active voxels and must be a positive size");
  for (auto it = grid.tree().cbeginValueAll(); it; ++it) {
    const float v = *it;
    if (v > 0.0f && std::isfinite(v)) continue;
    const openvdb::Vec3d w = grid.indexToWorld(it.getCoord());
    REBAY_FAIL("the grid '" << grid.getName() << "' in '" << file.string() << "' has the value " << v
                            << " at voxel " << it.getCoord() << " (world " << w.x() << ", " << w.y()
                            << ", " << w.z() << "); sizes must be positive and finite");
  }
}

}  // namespace

void ensure_openvdb_initialized() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

SizeFieldPtr read_vdb_size_field(const std::filesystem::path& file, const std::string& grid_name) {
  ensure_openvdb_initialized();
  std::error_code ec;
  REBAY_CHECK(std::filesystem::is_regular_file(file, ec),
              "the grid file '" << file.string() << "' does not exist (tried "
                                << std::filesystem::absolute(file, ec).string() << ")");
  openvdb::GridBase::Ptr base;
  try {
    openvdb::io::File vdb(file.string());
    vdb.open(false);  // no delayed loading: the file may be replaced while meshing
    if (!vdb.hasGrid(grid_name)) {
      std::string names;
      for (auto it = vdb.beginName(); it != vdb.endName(); ++it)
        names += (names.empty() ? "'" : ", '") + it.gridName() + "'";
      vdb.close();
      REBAY_FAIL("the file '" << file.string() << "' has no grid named '" << grid_name
                              << "' (grids present: " << (names.empty() ? "none" : names) << ")");
    }
    base = vdb.readGrid(grid_name);
    vdb.close();
  } catch (const openvdb::Exception& e) {
    REBAY_FAIL("cannot read the grid file '" << file.string() << "': " << e.what());
  }
  if (!base->isType<openvdb::FloatGrid>())
    REBAY_FAIL("the grid '" << grid_name << "' in '" << file.string() << "' holds "
                            << base->valueType() << " values (" << base->type()
                            << "); a FloatGrid (float values) of sizes is needed");
  openvdb::FloatGrid::Ptr grid = openvdb::gridPtrCast<openvdb::FloatGrid>(base);
  check_values(*grid, file);
  return std::make_shared<VdbSizeField>(grid);
}

}  // namespace rebay
