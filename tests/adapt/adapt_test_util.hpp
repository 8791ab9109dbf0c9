// Helpers of the adaptive-loop tests: temporary case directories, error capture, meshes from the
// mesher on simple domains.
#pragma once


#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "mesh/domain.hpp"
#include "rebay/mesher.hpp"
#include "size/size_field.hpp"
#include "test_scratch.hpp"

namespace rebay::adapt_test {

inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// A fresh directory with a case.toml holding `text`.
inline std::filesystem::path write_case(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = testing::scratch_directory("adapt_" + name);
  std::ofstream(dir / "case.toml") << text;
  return dir;
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A small valid flow case (a square channel around a square body); `extra` is appended.
inline std::string flow_case_text(const std::string& extra = "") {
  return R"([case]
name = "box"

[[geometry.boundary]]
type = "rectangle"
lower = [-2.0, -2.0]
upper = [2.0, 2.0]
marker = "farfield"

[[geometry.boundary]]
type = "polygon"
points = [[0.0, 0.0], [0.5, 0.0], [0.5, 0.2], [0.0, 0.2]]
marker = "body"

[size]
type = "uniform"
h = 0.2

[flow]
mach = 0.5

[boundary]
farfield = "far_field"
body = "slip_wall"
)" + extra;
}

// A mesh of `domain` by Rebay's method 2 with uniform size h, as a Mesh2.
inline Mesh2 uniform_mesh(const Domain& domain, double h) {
  return to_mesh2(generate_mesh(domain, UniformSizeField(h), MesherOptions{}));
}

inline Domain square_domain(double side = 1.0) {
  Domain d;
  d.loops.push_back(make_rectangle("square", Vec2(0, 0), Vec2(side, side), {"wall"}));
  return d;
}

}  // namespace rebay::adapt_test
