// libFuzzer target: the meshers fed with fuzzer-chosen inputs, validate() after every run.
//   mode 0  a point set (small integer lattices give duplicates, collinear runs and cocircular
//           sets; a scale byte moves them near 1e-200 or 1e200) -> delaunay_triangulate
//   mode 1  a star-shaped outer polygon with up to two star-shaped holes and a graded size field
//           -> generate_mesh (Rebay's method 1 or 2); holes may overlap or leave the domain,
//           which must be refused with rebay::Error
//   mode 2  an arbitrary polygon (mostly self-intersecting: must be refused) -> generate_mesh
// A produced mesh must pass validate() with the constrained Delaunay check and conform to the
// boundary (every boundary edge present, interior on its left, exterior on its right).
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "delaunay/delaunay.hpp"
#include "fuzz_error.hpp"
#include "fuzz_input.hpp"
#include "mesh/star.hpp"
#include "rebay/mesher.hpp"

namespace rebay::fuzz {
namespace {

constexpr const char* kTarget = "fuzz_mesher";
constexpr double kTwoPi = 6.283185307179586476925;

// h(x) = h0 (1 + g |x - c|): a graded field with a known Lipschitz bound.
class GradedField final : public SizeField {
 public:
  GradedField(double h0, double g, Vec2 c) : h0_(h0), g_(g), c_(c) {}
  double size(const Vec2& x) const override { return h0_ * (1.0 + g_ * (x - c_).norm()); }
  std::string name() const override { return "fuzz_graded"; }
  double lipschitz_bound() const override { return h0_ * g_; }

 private:
  double h0_, g_;
  Vec2 c_;
};

double scale_of(std::uint8_t s) {
  switch (s % 6) {
    case 0: return 1.0;
    case 1: return 1e-200;
    case 2: return 1e200;
    case 3: return 1e-7;
    case 4: return 0.1;
    default: return 1e7;
  }
}

void points_mode(Bytes& in) {
  const int n = in.in_range(0, 800);
  const int range = in.in_range(1, 1000);  // small ranges: duplicates, collinear and cocircular sets
  const double scale = scale_of(in.byte());
  const bool raw = in.byte() % 8 == 0;
  std::vector<Vec2> points;
  for (int i = 0; i < n && !in.empty(); ++i) {
    if (raw) {
      const Vec2 p(in.raw_double(), in.raw_double());
      if (std::isfinite(p.x()) && std::isfinite(p.y()) && std::fabs(p.x()) < 1e300 && std::fabs(p.y()) < 1e300)
        points.push_back(p);
    } else {
      points.emplace_back(scale * in.in_range(-range, range), scale * in.in_range(-range, range));
    }
  }
  const DelaunayResult r = delaunay_triangulate(points);
  const std::string v = validate(r.tri, {.check_delaunay = true});
  if (!v.empty()) fail(kTarget, "delaunay_triangulate: " + v);
}

std::vector<Vec2> star_polygon(Bytes& in, Vec2 centre, double radius, int max_vertices) {
  const int n = in.in_range(3, max_vertices);
  std::vector<double> steps(static_cast<std::size_t>(n));
  double total = 0;
  for (double& s : steps) total += (s = 1 + in.byte());
  std::vector<Vec2> p;
  double angle = 0;
  for (double s : steps) {
    const double r = radius * (0.2 + 0.8 * in.byte() / 255.0);
    p.push_back(centre + r * Vec2(std::cos(angle), std::sin(angle)));
    angle += kTwoPi * s / total;
  }
  return p;
}

void check_mesh(const PlanarMesh& mesh) {
  const std::string v = validate(mesh.tri, {.check_delaunay = true, .constrained_ok = true});
  if (!v.empty()) fail(kTarget, "generate_mesh: " + v);
  Triangulation copy = mesh.tri;
  copy.build_vert2tri();
  for (const BoundaryEdge& e : mesh.boundary.edges) {
    int slot = 0;
    const Index t = find_directed_edge(copy, e.a, e.b, slot);
    if (t == kNone) fail(kTarget, "boundary edge missing");
    if (copy.is_exterior(t) || !copy.is_constrained(t, slot) || !copy.is_exterior(copy.neighbour(t, slot)))
      fail(kTarget, "boundary edge with the wrong sides");
  }
  const Mesh2 m = to_mesh2(mesh);
  if (m.num_triangles() <= 0) fail(kTarget, "a mesh without triangles");
}

void mesher_mode(Bytes& in, bool star) {
  Domain domain;
  const double scale = in.byte() % 4 == 0 ? 1e-6 : 1.0;
  if (star) {
    domain.loops.push_back(make_polygon("outer", star_polygon(in, Vec2(0, 0), 100 * scale, 40), {"wall"}));
    const int holes = in.in_range(0, 2);
    for (int k = 0; k < holes; ++k) {
      const Vec2 c(scale * in.in_range(-80, 80), scale * in.in_range(-80, 80));
      domain.loops.push_back(make_polygon("hole" + std::to_string(k), star_polygon(in, c, scale * in.in_range(2, 40), 12),
                                          {"hole"}));
    }
  } else {
    const int n = in.in_range(3, 24);
    std::vector<Vec2> p;
    for (int i = 0; i < n; ++i) p.emplace_back(scale * in.in_range(-100, 100), scale * in.in_range(-100, 100));
    domain.loops.push_back(make_polygon("outer", p, {"wall"}));
  }
  const double h0 = scale * 200.0 / in.in_range(4, 80);
  const GradedField size(h0, in.in_range(0, 10) / 50.0, Vec2(scale * in.in_range(-100, 100), 0));
  MesherOptions options;
  options.method = in.byte() % 4 == 0 ? MeshMethod::kVoronoiVertex : MeshMethod::kVoronoiSegment;
  options.protection = in.byte() % 4 == 0 ? BoundaryProtection::kDiscardPoint : BoundaryProtection::kConstrainedCavity;
  options.smoothing_passes = in.in_range(0, 4);
  options.max_points = 30000;
  check_mesh(generate_mesh(domain, size, options));
}

}  // namespace
}  // namespace rebay::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rebay::fuzz::Bytes in(data, size);
  const int mode = in.byte() % 3;
  rebay::fuzz::run_expecting_clean_errors(rebay::fuzz::kTarget, [&] {
    if (mode == 0) rebay::fuzz::points_mode(in);
    else rebay::fuzz::mesher_mode(in, mode == 1);
  });
  return 0;
}
