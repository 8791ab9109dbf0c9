#include "euler2d/residual.hpp"

#include <utility>

#include "euler2d/boundary_conditions.hpp"

namespace rebay::euler2d {

SpatialOperator::SpatialOperator(const DualMesh* dual, const std::vector<Vec2>& points,
                                 const EulerOptions& options, std::vector<BcKind> bface_kind,
                                 const State& w_inf)
    : dual_(dual),
      scheme_(options.flux),
      params_{options.gamma, options.entropy_fix},
      limiter_(options.limiter),
      limiter_k_(options.limiter_k),
      bface_kind_(std::move(bface_kind)),
      w_inf_(w_inf),
      mach_(options.mach),
      alpha_deg_(options.alpha_deg),
      vortex_centre_(options.moment_centre),
      lsq_(*dual, points) {
  bface_point_.resize(dual->num_bfaces());
  for (Index f = 0; f < dual->num_bfaces(); ++f) bface_point_[f] = points[dual->bface2vert[f]];
  w_out_.assign(dual->num_bfaces(), w_inf_);
}

void SpatialOperator::set_far_field_circulation(double circulation) {
  for (Index f = 0; f < dual_->num_bfaces(); ++f)
    w_out_[f] = circulation != 0.0 && bface_kind_[f] == BcKind::far_field
                    ? vortex_far_field_state(bface_point_[f], vortex_centre_, circulation, params_.gamma, mach_,
                                             alpha_deg_)
                    : w_inf_;
}

void SpatialOperator::evaluate(const std::vector<State>& w, int order, std::vector<State>& r,
                               const Executor& ex) {
  const DualMesh& d = *dual_;
  const Index ne = d.num_edges(), nb = d.num_bfaces(), nv = d.num_vertices;
  const bool second = order >= 2;
  if (second) {
    lsq_.compute(d, w, grad_, ex);
    if (limiter_ == Limiter::none) {
      phi_.assign(nv, State::Ones());
    } else if (!limiter_frozen_) {
      venkatakrishnan_limiter(d, lsq_.edge_vector(), w, grad_, limiter_, limiter_k_, phi_, ex);
    }
  }

  edge_flux_.resize(ne);
  edge_fallback_.assign(ne, 0);
  const std::vector<Vec2>& ed = lsq_.edge_vector();
  ex.for_chunks(ne, [&](Index begin, Index end) {
    for (Index e = begin; e < end; ++e) {
      const Index a = d.edge2vert[2 * e], b = d.edge2vert[2 * e + 1];
      if (second) {
        const Vec2 half = 0.5 * ed[e];
        const State wl = w[a] + phi_[a].cwiseProduct(grad_[a] * half);
        const State wr = w[b] - phi_[b].cwiseProduct(grad_[b] * half);
        if (wl[0] > 0.0 && wl[3] > 0.0 && wr[0] > 0.0 && wr[3] > 0.0) {
          edge_flux_[e] = numerical_flux(scheme_, wl, wr, d.edge_normal[e], params_);
          continue;
        }
        edge_fallback_[e] = 1;
      }
      edge_flux_[e] = numerical_flux(scheme_, w[a], w[b], d.edge_normal[e], params_);
    }
  });

  bface_flux_.resize(nb);
  for (Index f = 0; f < nb; ++f)
    bface_flux_[f] = boundary_flux(bface_kind_[f], w[d.bface2vert[f]], w_out_[f], d.bface_normal[f], params_.gamma);

  r.resize(nv);
  ex.for_chunks(nv, [&](Index begin, Index end) {
    for (Index v = begin; v < end; ++v) {
      State sum = State::Zero();
      for (Index k = d.vert2edge_offset[v]; k < d.vert2edge_offset[v + 1]; ++k) {
        const Index e = d.vert2edge[k];
        if (d.edge2vert[2 * e] == v)
          sum += edge_flux_[e];
        else
          sum -= edge_flux_[e];
      }
      for (Index k = d.vert2bface_offset[v]; k < d.vert2bface_offset[v + 1]; ++k)
        sum += bface_flux_[d.vert2bface[k]];
      r[v] = sum;
    }
  });

  fallbacks_ = 0;
  for (char c : edge_fallback_) fallbacks_ += c;
  flux_evaluations_ += ne + nb;
}

void SpatialOperator::spectral_radii(const std::vector<State>& w, std::vector<double>& lambda,
                                     const Executor& ex) {
  const DualMesh& d = *dual_;
  const Index ne = d.num_edges(), nb = d.num_bfaces(), nv = d.num_vertices;
  const double g = params_.gamma;
  edge_lambda_.resize(ne);
  ex.for_chunks(ne, [&](Index begin, Index end) {
    for (Index e = begin; e < end; ++e)
      edge_lambda_[e] =
          face_spectral_radius(w[d.edge2vert[2 * e]], w[d.edge2vert[2 * e + 1]], d.edge_normal[e], g);
  });
  bface_lambda_.resize(nb);
  for (Index f = 0; f < nb; ++f) {
    const State& wi = w[d.bface2vert[f]];
    bface_lambda_[f] = face_spectral_radius(wi, wi, d.bface_normal[f], g);
  }
  lambda.resize(nv);
  ex.for_chunks(nv, [&](Index begin, Index end) {
    for (Index v = begin; v < end; ++v) {
      double sum = 0.0;
      for (Index k = d.vert2edge_offset[v]; k < d.vert2edge_offset[v + 1]; ++k)
        sum += edge_lambda_[d.vert2edge[k]];
      for (Index k = d.vert2bface_offset[v]; k < d.vert2bface_offset[v + 1]; ++k)
        sum += bface_lambda_[d.vert2bface[k]];
      lambda[v] = sum;
    }
  });
}

}  // namespace rebay::euler2d
