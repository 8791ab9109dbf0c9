// Small meshes, fields and helpers shared by the tests of the mesh file formats.
#pragma once

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/mesh_import.hpp"
#include "mesh/mesh2.hpp"
#include "mesh/mesh3.hpp"
#include "mesh/mesh_fields.hpp"
#include "test_scratch.hpp"

namespace rebay::test {

// An n x n grid of squares on [0, 1]^2 (slightly perturbed interior points, so coordinates are not
// round numbers), each split into two CCW triangles; boundary edges CCW with markers bottom, right,
// top, left.
inline Mesh2 square_mesh(int n = 4) {
  Mesh2 m;
  auto id = [n](int i, int j) { return static_cast<Index>(j * (n + 1) + i); };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      double x = static_cast<double>(i) / n, y = static_cast<double>(j) / n;
      if (i > 0 && i < n && j > 0 && j < n) {
        x += 0.013 * std::sin(7.0 * i + 3.0 * j);
        y += 0.011 * std::cos(5.0 * i - 2.0 * j);
      }
      m.points.emplace_back(x, y);
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.tri2vert.insert(m.tri2vert.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.tri2vert.insert(m.tri2vert.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  m.marker_names = {"bottom", "right", "top", "left"};
  for (int i = 0; i < n; ++i) {
    m.bedge2vert.insert(m.bedge2vert.end(), {id(i, 0), id(i + 1, 0)});
    m.bedge2marker.push_back(0);
  }
  for (int j = 0; j < n; ++j) {
    m.bedge2vert.insert(m.bedge2vert.end(), {id(n, j), id(n, j + 1)});
    m.bedge2marker.push_back(1);
  }
  for (int i = n; i > 0; --i) {
    m.bedge2vert.insert(m.bedge2vert.end(), {id(i, n), id(i - 1, n)});
    m.bedge2marker.push_back(2);
  }
  for (int j = n; j > 0; --j) {
    m.bedge2vert.insert(m.bedge2vert.end(), {id(0, j), id(0, j - 1)});
    m.bedge2marker.push_back(3);
  }
  return m;
}

// A cube [0, 1]^3 of n^3 cells, each split into 6 positive tetrahedra (Kuhn subdivision); boundary
// faces outward, marker "wall" on z = 0, "lid" on z = 1 and "side" elsewhere.
inline Mesh3 cube_mesh(int n = 2) {
  Mesh3 m;
  auto id = [n](int i, int j, int k) { return static_cast<Index>((k * (n + 1) + j) * (n + 1) + i); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        m.points.emplace_back(static_cast<double>(i) / n, static_cast<double>(j) / n, static_cast<double>(k) / n);
  // Kuhn: the 6 paths from corner 000 to 111 through the cube's edges.
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& p : perms) {
          int c[3] = {i, j, k};
          Index v[4];
          v[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[p[s]];
            v[s + 1] = id(c[0], c[1], c[2]);
          }
          const bool even = (p[0] == 0 && p[1] == 1) || (p[0] == 1 && p[1] == 2) || (p[0] == 2 && p[1] == 0);
          if (!even) std::swap(v[2], v[3]);  // odd permutations give negative volume
          m.tet2vert.insert(m.tet2vert.end(), {v[0], v[1], v[2], v[3]});
        }
  m.marker_names = {"wall", "lid", "side"};
  io::derive_boundary(m, {});
  for (Index f = 0; f < m.num_boundary_faces(); ++f) {
    double zmax = 0.0, zmin = 1.0;
    for (int j = 0; j < 3; ++j) {
      const double z = m.points[m.bface2vert[3 * f + j]].z();
      zmax = std::max(zmax, z);
      zmin = std::min(zmin, z);
    }
    m.bface2marker[f] = zmax == 0.0 ? 0 : (zmin == 1.0 ? 1 : 2);
  }
  return m;
}

// A fresh directory under the system's temporary directory, removed when the test ends.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(testing::scratch_path("io_" + name)) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {  // REBAY_KEEP_TEST_FILES=1 keeps the files for a look
    if (std::getenv("REBAY_KEEP_TEST_FILES") != nullptr) return;
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  operator const std::filesystem::path&() const { return path_; }
  std::filesystem::path operator/(const std::filesystem::path& p) const { return path_ / p; }
  std::string string() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};


inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// Runs a shell command, returns (exit code, combined output).
inline std::pair<int, std::string> run(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return {-1, ""};
  char buf[4096];
  while (std::fgets(buf, sizeof(buf), pipe) != nullptr) out += buf;
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// Python with meshio (Debian's python3-meshio lives in the system interpreter, not a pyenv one).
inline std::string python_with_meshio() {
  for (const char* py : {"/usr/bin/python3", "python3"}) {
    if (run(std::string(py) + " -c 'import meshio'").first == 0) return py;
  }
  return "";
}

// The message of the rebay::Error thrown by f, or "" if none.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace rebay::test
