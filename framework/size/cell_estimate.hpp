// The predicted cell count of a size field, checked before meshing (`--max-cells`).
//
//   N = integral over the domain of 1 / (1.3 rho(x)^2),   rho = h / sqrt(3)
//
// (rho is the circumradius of the equilateral triangle of edge h, whose area is 1.3 rho^2). The
// integral is sampled: a grid of about 16k cells over the box, each cell sub-sampled where the size
// at its corners and centre is smaller than the cell. With closed polygons given, only cells whose
// centre lies inside them (even-odd rule: an outer boundary and its holes) count.
#pragma once

#include <span>

#include "size/size_context.hpp"
#include "size/size_field.hpp"

namespace rebay {

inline constexpr double kDefaultMaxCells = 5e7;

double predicted_cell_count(const SizeField& field, const Box2& box,
                            std::span<const BoundaryPolyline> polygons = {});

// Throws rebay::Error with the estimate if it exceeds max_cells; returns the estimate otherwise.
double check_predicted_cell_count(const SizeField& field, const Box2& box,
                                  std::span<const BoundaryPolyline> polygons = {},
                                  double max_cells = kDefaultMaxCells);

}  // namespace rebay
