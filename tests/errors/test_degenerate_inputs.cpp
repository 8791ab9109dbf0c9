// Degenerate but valid inputs never fail (issue 8): each gives a valid mesh (validate() with the
// (constrained) Delaunay check) or a clear refusal, within a deadline. The work runs on a thread;
// if the deadline passes the test reports it and ends the process (a hang must not wait for
// ctest's timeout). Covered elsewhere: the 10^6-point grid and 1e-200 / 1e200 Delaunay inputs
// (tests/delaunay/test_degenerate_large.cpp).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <future>
#include <thread>

#include "core/error.hpp"
#include "delaunay/delaunay.hpp"
#include "quality/quality.hpp"
#include "rebay/mesher.hpp"

namespace rebay {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Generous for a loaded 2-core machine and the sanitizer build; each case takes about a second alone.
constexpr double kDeadlineSeconds = 240;

void within_deadline(const char* what, const std::function<void()>& work) {
  std::packaged_task<void()> task(work);
  std::future<void> done = task.get_future();
  std::thread worker(std::move(task));
  if (done.wait_for(std::chrono::duration<double>(kDeadlineSeconds)) != std::future_status::ready) {
    std::fprintf(stderr, "%s: no result after %.0f s (a hang)\n", what, kDeadlineSeconds);
    std::fflush(stderr);
    std::_Exit(3);
  }
  worker.join();
  done.get();  // rethrows a test failure's exception, if any
}

void expect_valid_delaunay(const std::vector<Vec2>& p) {
  const DelaunayResult r = delaunay_triangulate(p);
  EXPECT_EQ(validate(r.tri, {.check_delaunay = true}), "");
  EXPECT_GT(r.tri.num_real_triangles(), 0);
}

// generate_mesh either succeeds with a valid, boundary-conforming mesh or refuses with a message.
void expect_mesh_or_refusal(const Domain& d, const SizeField& size, const char* refusal_fragment) {
  try {
    const PlanarMesh mesh = generate_mesh(d, size, MesherOptions{});
    EXPECT_EQ(validate(mesh.tri, {.check_delaunay = true, .constrained_ok = true}), "");
    EXPECT_GT(to_mesh2(mesh).num_triangles(), 0);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(refusal_fragment), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("internal"), std::string::npos) << e.what();
  }
}

TEST(DegenerateInputs, AllPointsOnOneCircle) {
  within_deadline("circle", [] {
    std::vector<Vec2> p;
    for (int i = 0; i < 20000; ++i) p.emplace_back(std::cos(2 * kPi * i / 20000), std::sin(2 * kPi * i / 20000));
    expect_valid_delaunay(p);
    // Exactly cocircular: the integer points of x^2 + y^2 = 5525^2.
    std::vector<Vec2> q;
    const long r = 5525;
    for (long x = -r; x <= r; ++x) {
      const long y2 = r * r - x * x;
      const long y = std::lround(std::sqrt(static_cast<double>(y2)));
      if (y * y != y2) continue;
      q.emplace_back(static_cast<double>(x), static_cast<double>(y));
      if (y != 0) q.emplace_back(static_cast<double>(x), static_cast<double>(-y));
    }
    ASSERT_GT(q.size(), 30u);
    expect_valid_delaunay(q);
  });
}

TEST(DegenerateInputs, CollinearButOne) {
  within_deadline("collinear", [] {
    std::vector<Vec2> p;
    for (int i = 0; i < 100000; ++i) p.emplace_back(static_cast<double>(i), 3.0 * i);  // exactly on a line
    p.emplace_back(5.0, -1.0);
    const DelaunayResult r = delaunay_triangulate(p);
    EXPECT_EQ(validate(r.tri, {.check_delaunay = true}), "");
    EXPECT_EQ(r.dimension, 2);
  });
}

TEST(DegenerateInputs, PolygonWithAHundredThousandVertices) {
  within_deadline("polygon 1e5", [] {
    std::vector<Vec2> v;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
      const double t = 2 * kPi * i / n, r = 1.0 + 0.1 * std::sin(12 * t);
      v.emplace_back(r * std::cos(t), r * std::sin(t));
    }
    Domain d;
    d.loops.push_back(make_polygon("wavy", v, {"wall"}));
    const UniformSizeField size(0.05);
    const PlanarMesh mesh = generate_mesh(d, size, MesherOptions{});
    EXPECT_EQ(validate(mesh.tri, {.check_delaunay = true, .constrained_ok = true}), "");
    EXPECT_GE(to_mesh2(mesh).num_points(), n);
  });
}

TEST(DegenerateInputs, HolesWithin1e12OfEachOther) {
  within_deadline("close holes", [] {
    Domain d;
    d.loops.push_back(make_rectangle("box", Vec2(0, 0), Vec2(4, 3), {"wall"}));
    d.loops.push_back(make_rectangle("left", Vec2(1, 1), Vec2(2, 2), {"hole"}));
    d.loops.push_back(make_rectangle("right", Vec2(2 + 1e-12, 1), Vec2(3, 2), {"hole"}));
    const UniformSizeField size(0.2);
    expect_mesh_or_refusal(d, size, "'left' and 'right'");
    // Corner to corner, 1e-12 apart diagonally.
    Domain c;
    c.loops.push_back(make_rectangle("box", Vec2(0, 0), Vec2(4, 4), {"wall"}));
    c.loops.push_back(make_rectangle("a", Vec2(1, 1), Vec2(2, 2), {"hole"}));
    c.loops.push_back(make_rectangle("b", Vec2(2 + 1e-12, 2 + 1e-12), Vec2(3, 3), {"hole"}));
    expect_mesh_or_refusal(c, size, "'a' and 'b'");
  });
}

// The mesher at extreme scales: a domain with coordinates beyond 1e60 or an extent below 1e-60 is
// refused up front, with a message that says to rescale (before this check, 1e-150 meshed coarser than
// asked with sigma underflowing to 0, 1e80 crashed in the quality report, 1e150 failed in orient2d).
// Just inside the range, the mesh is valid and as fine as asked.
TEST(DegenerateInputs, MeshingNearTheEndsOfTheDoubleRange) {
  within_deadline("extreme scales", [] {
    auto domain = [](double scale) {
      Domain d;
      d.loops.push_back(make_rectangle("box", Vec2(0, 0), Vec2(4 * scale, 3 * scale), {"wall"}));
      d.loops.push_back(make_circle("hole", Vec2(2 * scale, 1.5 * scale), 0.5 * scale));
      return d;
    };
    for (double scale : {1e-150, 1e150, 1e-200, 1e200, 1e-80, 1e80}) {
      try {
        generate_mesh(domain(scale), UniformSizeField(0.2 * scale), MesherOptions{});
        ADD_FAILURE() << "scale " << scale << " was meshed";
      } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("rescale the geometry"), std::string::npos) << e.what();
      }
    }
    const auto reference = to_mesh2(generate_mesh(domain(1.0), UniformSizeField(0.2), MesherOptions{}));
    for (double scale : {1e-50, 1e50}) {
      const PlanarMesh mesh = generate_mesh(domain(scale), UniformSizeField(0.2 * scale), MesherOptions{});
      EXPECT_EQ(validate(mesh.tri, {.check_delaunay = true, .constrained_ok = true}), "") << scale;
      const Mesh2 m = to_mesh2(mesh);
      EXPECT_NEAR(m.num_triangles(), reference.num_triangles(), 0.05 * reference.num_triangles()) << scale;
      EXPECT_GT(measure_quality(m, nullptr).fraction_sigma_095, 0.8) << scale;
    }
  });
}

}  // namespace
}  // namespace rebay
