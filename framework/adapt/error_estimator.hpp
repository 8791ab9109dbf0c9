// Solution-error estimators of the adaptive loop: from nodal sensor fields on the current mesh to a
// nodal target size h for the next mesh.
//
// Hessian (interpolation-error) estimator. The P1 interpolation error of u on a triangle of edge h is
// modelled as e = lambda h^2 / 8, lambda = max |eigenvalue| of the recovered Hessian (the isotropic
// reduction; 1/8 as for linear interpolation in 1D). With the vertex density d = 2 / (sqrt(3) h^2)
// (equilateral triangles, two per vertex), the L^p error and the vertex count are
//
//   E^p = int (lambda h^2 / 8)^p dx = int (lambda / (4 sqrt(3) d))^p dx,    N = int d dx.
//
// Minimising E for a given N (Lagrange: -p (lambda / (4 sqrt 3))^p d^(-p-1) + mu = 0) gives
// d ~ lambda^(p/(p+1)), that is
//
//   h(x) = C lambda(x)^(-p/(2p+2)),    C^2 = 2 / (sqrt(3) N) int lambda^(p/(p+1)) dx,
//
// and the optimal error E = (1 / (4 sqrt 3)) (int lambda^(p/(p+1)) dx)^((p+1)/p) / N, so a tolerance
// E = tol asks for N = (int lambda^q)^(1/q) / (4 sqrt(3) tol), q = p/(p+1). (p = infinity would be
// equidistribution of the local error, h ~ lambda^(-1/2); p = 1 concentrates points less at shocks.)
// With hmin and hmax the sizes are clamped, and C is found by bisection so that the clamped field
// still integrates to N vertices. Several sensors: each sensor's Hessian is divided by its reference
// scale and the size is the minimum over the sensors, h = min_s C lambda_s^(-e) = C (max_s
// lambda_s)^(-e), one constant C for all, so the count is still N.
//
// Loehner-type indicator (Loehner 1987, edge form): per edge ij with e = x_j - x_i and recovered
// gradients g,
//
//   E_ij = |(g_j - g_i) . e| / (|g_i . e| + |g_j . e| + eps (|u_i| + |u_j| + 2 s)),
//
// a normalised second difference in [0, 1] (s the sensor's scale; eps filters noise where u is
// smooth); E_i = the maximum over the edges at i and over the sensors. Where E ~ h (smooth u) the
// size h_new = C h_old / max(E, 1e-3) equidistributes E; at a discontinuity (E ~ 1 whatever h) it
// refines by a constant factor per cycle. h_new / h_old is limited to [1/refine_limit,
// refine_limit], and C is again set by bisection so that the field integrates to N vertices.
//
// Gradation (options.gradation = g > 0) lowers the sizes next to small ones, so it adds vertices; the
// bisection for C counts the graded field, so the graded field still integrates to N.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "mesh/mesh2.hpp"

namespace rebay {

struct SensorField {
  std::string name;
  std::span<const double> values;  // one per mesh point
  double scale = 1.0;              // reference magnitude (the free-stream value, > 0)
};

struct EstimateOptions {
  double complexity = 0.0;   // target vertex count N (> 0), or 0 with a tolerance
  double tolerance = 0.0;    // hessian: target L^p interpolation error (used when complexity = 0)
  double p = 1.0;            // hessian: the norm
  double hmin = 0.0;         // 0: none
  double hmax = 0.0;         // 0: none
  double gradation = 0.0;    // > 0: the sizes are graded on the mesh (adapt/nodal_gradation.hpp), and the
                             // count N is that of the graded field
  double epsilon = 0.05;     // loehner: noise filter
  double refine_limit = 4.0; // loehner: largest change of h per cycle
  double max_points = 2e6;   // refuse a tolerance that asks for more vertices
  // Optional per-point upper bound of h (e.g. the first mesh's size field: adaptation then refines
  // the first mesh but never coarsens it); empty: none. Applied before hmin and hmax, and counted.
  std::span<const double> upper_bound;
};

struct SizeEstimate {
  std::vector<double> h;          // per mesh point: the new target edge length
  std::vector<double> indicator;  // per point: hessian: lambda h_old^2 / 8; loehner: E_i
  double constant = 0.0;          // C
  double target_vertices = 0.0;   // N asked for (from the complexity or the tolerance)
  double predicted_vertices = 0.0;  // int 2 / (sqrt(3) h^2) of the clamped field
  double estimated_error = 0.0;   // hessian: the L^p error of the current mesh by the model
};

// Throws rebay::Error for a sensor of the wrong length, or no target.
SizeEstimate hessian_sizes(const Mesh2& mesh, std::span<const SensorField> sensors, const EstimateOptions& options);
SizeEstimate loehner_sizes(const Mesh2& mesh, std::span<const SensorField> sensors, const EstimateOptions& options);

// int 2 / (sqrt(3) h^2) dx over the mesh with nodal h and lumped areas: the vertex count that a mesh of
// equilateral triangles of edge h would have.
double predicted_vertex_count(const Mesh2& mesh, std::span<const double> h);

}  // namespace rebay
