#include "euler2d/newton_operator.hpp"

#include <cmath>
#include <limits>

namespace rebay::euler2d {

NewtonOperator::NewtonOperator(SpatialOperator* op, const std::vector<State>* u, const std::vector<State>* r0,
                               const std::vector<double>* diag, int order, double gamma, const Executor* ex)
    : op_(op), u_(u), r0_(r0), diag_(diag), order_(order), gamma_(gamma), ex_(ex) {
  double sum = 0.0;
  for (const State& s : *u_) sum += s.squaredNorm();
  u_norm_ = std::sqrt(sum);
}

void NewtonOperator::multiply(const double* x, double* y) const {
  const auto nv = static_cast<Index>(u_->size());
  const auto n = static_cast<std::ptrdiff_t>(4 * nv);
  double sum = 0.0;
  for (std::ptrdiff_t i = 0; i < n; ++i) sum += x[i] * x[i];
  const double x_norm = std::sqrt(sum);
  if (x_norm == 0.0) {
    for (std::ptrdiff_t i = 0; i < n; ++i) y[i] = 0.0;
    return;
  }
  const std::vector<State>& u = *u_;
  double eps = std::sqrt(std::numeric_limits<double>::epsilon()) * (1.0 + u_norm_) / x_norm;
  w_.resize(u.size());
  for (int attempt = 0;; ++attempt) {
    int bad = 0;
    for (Index v = 0; v < nv; ++v) {
      const State up = u[v] + eps * Eigen::Map<const State>(x + 4 * static_cast<std::ptrdiff_t>(v));
      w_[v] = primitive_from_conservative(up, gamma_);
      bad += is_physical(w_[v]) ? 0 : 1;
    }
    if (bad == 0 || attempt >= 10) break;
    eps *= 0.01;
  }
  op_->evaluate(w_, order_, r_, *ex_);
  ++evaluations_;
  const std::vector<State>& r0 = *r0_;
  const std::vector<double>& d = *diag_;
  const double inv = 1.0 / eps;
  ex_->for_chunks(nv, [&](Index begin, Index end) {
    for (Index v = begin; v < end; ++v) {
      const auto o = 4 * static_cast<std::ptrdiff_t>(v);
      Eigen::Map<State>(y + o) = inv * (r_[v] - r0[v]) + d[v] * Eigen::Map<const State>(x + o);
    }
  });
}

}  // namespace rebay::euler2d
