// Checks shared by the mesher tests: validity, boundary conformity, and the paper's figures.
#pragma once

#include <gtest/gtest.h>

#include "geometry/predicates.hpp"
#include "mesh/star.hpp"
#include "rebay/mesher.hpp"

namespace rebay::testing {

// validate() (with the constrained Delaunay check), every boundary edge present with an interior
// triangle on its left and an exterior one on its right, and interior triangles meeting exterior
// ones only across boundary edges.
inline void expect_valid_conforming(const PlanarMesh& mesh) {
  const Triangulation& tri = mesh.tri;
  ASSERT_EQ(validate(tri, {.check_delaunay = true, .constrained_ok = true}), "");
  Triangulation copy = tri;
  copy.build_vert2tri();
  for (const BoundaryEdge& e : mesh.boundary.edges) {
    int slot = 0;
    const Index t = find_directed_edge(copy, e.a, e.b, slot);
    ASSERT_NE(t, kNone) << "boundary edge " << e.a << "-" << e.b << " is missing";
    EXPECT_FALSE(copy.is_exterior(t));
    EXPECT_TRUE(copy.is_constrained(t, slot));
    EXPECT_TRUE(copy.is_exterior(copy.neighbour(t, slot)));
  }
  // Interior triangles touch exterior ones only across boundary edges.
  for (Index t = 0; t < tri.num_triangles(); ++t) {
    if (!tri.is_real(t) || tri.is_exterior(t)) continue;
    for (int k = 0; k < 3; ++k) {
      if (tri.is_exterior(tri.neighbour(t, k))) {
        EXPECT_TRUE(tri.is_constrained(t, k));
      }
    }
  }
}

}  // namespace rebay::testing
