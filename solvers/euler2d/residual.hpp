// The spatial operator of the vertex-centred, edge-based finite-volume scheme on the median dual:
//   R_i = sum_{edges (i,j)} F(W_L, W_R, n_ij) + sum_{boundary faces of i} F_b(W_i, n_b),
// the net flux out of dual cell i (integrated over its boundary), so dU_i/dt = -R_i / |C_i|.
// W_L, W_R are the nodal states (first order) or the limited MUSCL extrapolations to the edge
// midpoint (second order); if an extrapolated density or pressure is not positive, that edge falls
// back to first order. Edge fluxes are computed per edge in parallel and gathered per vertex in
// CSR order, so the result does not depend on the thread count.
#pragma once

#include <vector>

#include "euler2d/dual_mesh.hpp"
#include "euler2d/euler_options.hpp"
#include "euler2d/executor.hpp"
#include "euler2d/numerical_flux.hpp"
#include "euler2d/reconstruction.hpp"

namespace rebay::euler2d {

class SpatialOperator {
 public:
  SpatialOperator() = default;
  // bface_kind: the boundary condition of each boundary face of dual.
  SpatialOperator(const DualMesh* dual, const std::vector<Vec2>& points, const EulerOptions& options,
                  std::vector<BcKind> bface_kind, const State& w_inf);

  // Residual from primitive nodal states w. order 1 or 2.
  void evaluate(const std::vector<State>& w, int order, std::vector<State>& r, const Executor& ex);
  // Per vertex: sum over its dual faces of (|u.n| + c |n|), for the local time step.
  void spectral_radii(const std::vector<State>& w, std::vector<double>& lambda, const Executor& ex);

  // A frozen limiter keeps the last computed phi (deep convergence of limited schemes).
  void set_limiter_frozen(bool frozen) { limiter_frozen_ = frozen && !phi_.empty(); }
  bool limiter_frozen() const { return limiter_frozen_; }
  // Number of edges that fell back to first order in the last evaluate().
  Index first_order_fallbacks() const { return fallbacks_; }
  // Flux evaluations so far (edges and boundary faces), for the benchmark.
  long long flux_evaluations() const { return flux_evaluations_; }

  const std::vector<BcKind>& bface_kind() const { return bface_kind_; }
  const State& free_stream() const { return w_inf_; }
  // The outside state of boundary face f (free stream, or vortex-corrected on far-field faces).
  const State& outside_state(Index f) const { return w_out_[f]; }
  // Far-field point-vortex correction with this circulation (0: plain free stream).
  void set_far_field_circulation(double circulation);
  const FluxParams& flux_params() const { return params_; }
  FluxScheme scheme() const { return scheme_; }

 private:
  const DualMesh* dual_ = nullptr;
  FluxScheme scheme_ = FluxScheme::roe;
  FluxParams params_;
  Limiter limiter_ = Limiter::venkatakrishnan_wang;
  double limiter_k_ = 0.05;
  std::vector<BcKind> bface_kind_;
  State w_inf_ = State::Zero();
  double mach_ = 0.0, alpha_deg_ = 0.0;
  Vec2 vortex_centre_ = Vec2::Zero();
  std::vector<Vec2> bface_point_;
  std::vector<State> w_out_;
  LeastSquaresGradient lsq_;

  std::vector<Gradient> grad_;
  std::vector<State> phi_;
  bool limiter_frozen_ = false;
  std::vector<State> edge_flux_, bface_flux_;
  std::vector<double> edge_lambda_, bface_lambda_;
  std::vector<char> edge_fallback_;
  Index fallbacks_ = 0;
  long long flux_evaluations_ = 0;
};

}  // namespace rebay::euler2d
