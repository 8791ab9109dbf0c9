#include "euler2d/newton_operator.hpp"

#include <algorithm>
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
  // |x| as fixed chunks of vertices summed in chunk order (the same bits for any thread count).
  constexpr Index kChunk = 2048;
  const Index nc = (nv + kChunk - 1) / kChunk;
  std::vector<double> partial(static_cast<std::size_t>(nc), 0.0);
  ex_->for_tasks(nc, [&](Index c) {
    const Eigen::Map<const Eigen::VectorXd> xs(x + 4 * static_cast<std::ptrdiff_t>(c) * kChunk,
                                              4 * static_cast<std::ptrdiff_t>(std::min(kChunk, nv - c * kChunk)));
    partial[c] = xs.squaredNorm();
  });
  double sum = 0.0;
  for (double p : partial) sum += p;
  const double x_norm = std::sqrt(sum);
  if (x_norm == 0.0) {
    for (std::ptrdiff_t i = 0; i < n; ++i) y[i] = 0.0;
    return;
  }
  const std::vector<State>& u = *u_;
  double eps = std::sqrt(std::numeric_limits<double>::epsilon()) * (1.0 + u_norm_) / x_norm;
  w_.resize(u.size());
  std::vector<char> bad(static_cast<std::size_t>(nc), 0);
  for (int attempt = 0;; ++attempt) {
    ex_->for_tasks(nc, [&](Index c) {
      char b = 0;
      for (Index v = c * kChunk; v < std::min(nv, (c + 1) * kChunk); ++v) {
        const State up = u[v] + eps * Eigen::Map<const State>(x + 4 * static_cast<std::ptrdiff_t>(v));
        w_[v] = primitive_from_conservative(up, gamma_);
        b = static_cast<char>(b | (is_physical(w_[v]) ? 0 : 1));
      }
      bad[c] = b;
    });
    if (std::find(bad.begin(), bad.end(), char{1}) == bad.end() || attempt >= 10) break;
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

void PermutedNewtonOperator::multiply(const double* x, double* y) const {
  const std::vector<rebay::Index>& new2old = *new2old_;
  const auto nv = static_cast<rebay::Index>(new2old.size());
  xo_->resize(4 * new2old.size());
  yo_->resize(4 * new2old.size());
  double* xo = xo_->data();
  const double* yo = yo_->data();
  const Executor& ex = *a_->executor();
  ex.for_chunks(nv, [&](rebay::Index begin, rebay::Index end) {
    for (rebay::Index k = begin; k < end; ++k)
      Eigen::Map<State>(xo + 4 * static_cast<std::ptrdiff_t>(new2old[k])) =
          Eigen::Map<const State>(x + 4 * static_cast<std::ptrdiff_t>(k));
  });
  a_->multiply(xo, yo_->data());
  ex.for_chunks(nv, [&](rebay::Index begin, rebay::Index end) {
    for (rebay::Index k = begin; k < end; ++k)
      Eigen::Map<State>(y + 4 * static_cast<std::ptrdiff_t>(k)) =
          Eigen::Map<const State>(yo + 4 * static_cast<std::ptrdiff_t>(new2old[k]));
  });
}

}  // namespace rebay::euler2d
