#include "tet/tet_domain.hpp"

#include <chrono>

#include "core/error.hpp"

namespace rebay {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

SurfaceMesh domain_surface(const TetDomain& domain, const SizeField& size, const MesherOptions& surface_options,
                           double* seconds) {
  const auto t0 = Clock::now();
  SurfaceMesh surface;
  Vec3 lo, hi;
  if (domain.box) {
    surface = mesh_box_surface(domain.box->lower, domain.box->upper, size, surface_options, domain.box->markers);
    lo = domain.box->lower, hi = domain.box->upper;
  } else {
    surface = domain.outer;
    check_closed_surface(surface, "the outer surface");
    const double v6 = enclosed_volume6(surface);
    REBAY_CHECK(v6 != 0.0, "the outer surface encloses no volume");
    if (v6 < 0) {  // facing inwards: turn it around
      SurfaceMesh flipped;
      append_surface(flipped, surface, true);
      surface = std::move(flipped);
    }
    lo = hi = surface.points.at(0);
    for (const Vec3& p : surface.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  for (std::size_t i = 0; i < domain.holes.size(); ++i) {
    const SurfaceMesh& hole = domain.holes[i];
    const std::string what = "hole " + std::to_string(i + 1);
    check_closed_surface(hole, what);
    for (const Vec3& p : hole.points)
      REBAY_CHECK((p.array() > lo.array()).all() && (p.array() < hi.array()).all(),
                  what << ": the point (" << p.x() << ", " << p.y() << ", " << p.z()
                       << ") is not strictly inside the outer boundary's box");
    // A hole's triangles face into the hole: its enclosed volume, seen from its normals, is negative.
    append_surface(surface, hole, enclosed_volume6(hole) > 0);
  }
  if (seconds) *seconds = seconds_since(t0);
  return surface;
}

TetMeshResult mesh_tet_domain(const TetDomain& domain, const SizeField& size, const TetMeshOptions& options) {
  TetMeshResult r;
  const auto t0 = Clock::now();
  SurfaceMesh surface = domain_surface(domain, size, options.surface, &r.seconds_surface);
  r.surface_triangles = surface.num_triangles();
  auto t1 = Clock::now();
  r.volume = tetrahedralise_surface(std::move(surface));
  r.seconds_boundary = seconds_since(t1);
  t1 = Clock::now();
  r.stats = generate_volume(r.volume, size, options.volume);
  r.seconds_volume = seconds_since(t1);
  if (options.remove_slivers) {
    t1 = Clock::now();
    r.sliver_stats = remove_slivers(r.volume, options.slivers);
    r.seconds_slivers = seconds_since(t1);
  } else {
    r.sliver_stats.min_dihedral_before = r.sliver_stats.min_dihedral_after = min_dihedral_deg(r.volume.tet);
  }
  r.mesh = to_mesh3(r.volume);
  r.seconds = seconds_since(t0);
  return r;
}

}  // namespace rebay
