// The discretised boundary: points placed along every curve piece with the spacing the size field
// asks for, and the boundary edges between them with their markers (paper section 4).
#pragma once

#include <string>
#include <vector>

#include "core/types.hpp"
#include "mesh/domain.hpp"
#include "size/size_field.hpp"

namespace rebay {

struct BoundaryEdge {
  Index a, b;        // vertex ids; the domain lies to the left of a -> b
  Index piece;       // global piece id (BoundaryMesh::pieces)
  double s_a, s_b;   // curve parameters of a and b on that piece
};

struct BoundaryMesh {
  std::vector<Vec2> points;
  std::vector<BoundaryEdge> edges;
  std::vector<Index> vert2loop;               // loop of each boundary vertex
  std::vector<CurvePiece> pieces;             // flattened pieces of the domain (copies: the mesh
                                              // outlives the Domain and adapts on the curves)
  std::vector<Index> piece2loop;
  std::vector<Index> piece2marker;            // index into marker_names
  std::vector<std::string> marker_names;
  std::vector<std::string> loop_names;

  Index marker_of(const BoundaryEdge& e) const { return piece2marker[e.piece]; }
};

// Places points on each piece so that consecutive points are one local h apart (the number of
// segments is the rounded integral of ds / h along the piece). Piece endpoints are kept. The outer
// loop is oriented CCW and holes CW. Throws rebay::Error naming the curve for bad geometry.
BoundaryMesh discretise_boundary(const Domain& domain, const SizeField& size);

// Checks the discretised boundary: no two edges intersect or touch (other than consecutive edges at
// their shared vertex), every hole lies inside the outer boundary and outside every other hole.
// Throws rebay::Error naming the curves involved and a place.
void validate_boundary(const BoundaryMesh& boundary);

}  // namespace rebay
