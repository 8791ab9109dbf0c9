#include "euler2d/gmres.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rebay::euler2d {

namespace {

constexpr Eigen::Index kChunk = 8192;

Index chunks(Eigen::Index n) { return static_cast<Index>((n + kChunk - 1) / kChunk); }

}  // namespace

double Gmres::dot(const Eigen::VectorXd& p, const Eigen::VectorXd& q, const Executor& ex) {
  const Eigen::Index n = p.size();
  const Index nc = chunks(n);
  partial_.assign(static_cast<std::size_t>(nc), 0.0);
  ex.for_tasks(nc, [&](Index c) {
    const Eigen::Index begin = c * kChunk, len = std::min(kChunk, n - begin);
    partial_[c] = p.segment(begin, len).dot(q.segment(begin, len));
  });
  double s = 0.0;
  for (double x : partial_) s += x;
  return s;
}

double Gmres::orthogonalise(int k, Eigen::VectorXd& w, std::vector<double>& h, double* norm_before,
                            const Executor& ex) {
  const Eigen::Index n = w.size();
  const Index nc = chunks(n);
  const auto stride = static_cast<std::size_t>(k) + 1;  // k dot products and |w|^2
  partial_.assign(static_cast<std::size_t>(nc) * stride, 0.0);
  ex.for_tasks(nc, [&](Index c) {
    const Eigen::Index begin = c * kChunk, len = std::min(kChunk, n - begin);
    const auto ws = w.segment(begin, len);
    double* out = partial_.data() + static_cast<std::size_t>(c) * stride;
    for (int j = 0; j < k; ++j) out[j] = v_[static_cast<std::size_t>(j)].segment(begin, len).dot(ws);
    out[k] = ws.squaredNorm();
  });
  std::vector<double> coef(stride, 0.0);
  for (Index c = 0; c < nc; ++c)
    for (std::size_t j = 0; j < stride; ++j) coef[j] += partial_[static_cast<std::size_t>(c) * stride + j];
  for (std::size_t j = 0; j + 1 < stride; ++j) h[j] += coef[j];
  if (norm_before != nullptr) *norm_before = std::sqrt(coef[stride - 1]);
  std::vector<double> norm2(static_cast<std::size_t>(nc), 0.0);
  ex.for_tasks(nc, [&](Index c) {
    const Eigen::Index begin = c * kChunk, len = std::min(kChunk, n - begin);
    auto ws = w.segment(begin, len);
    for (int j = 0; j < k; ++j) ws.noalias() -= coef[static_cast<std::size_t>(j)] * v_[static_cast<std::size_t>(j)].segment(begin, len);
    norm2[c] = ws.squaredNorm();
  });
  double s = 0.0;
  for (double x : norm2) s += x;
  return std::sqrt(s);
}

GmresReport Gmres::solve(const LinearOperator& a, const BlockIlu0& m, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                         int max_iterations, int restart, double tolerance, const Executor& ex) {
  GmresReport report;
  const Eigen::Index n = b.size();
  x.setZero(n);
  restart = std::max(1, std::min(restart, max_iterations));
  if (std::sqrt(dot(b, b, ex)) <= std::numeric_limits<double>::min()) return report;
  if (static_cast<int>(v_.size()) < restart + 1) v_.resize(static_cast<std::size_t>(restart) + 1);
  for (auto& v : v_) v.resize(n);
  w_.resize(n);
  t_.resize(n);

  // r0 = M^-1 b (x = 0).
  m.apply(b.data(), v_[0].data());
  double beta = std::sqrt(dot(v_[0], v_[0], ex));
  const double r0_norm = beta;
  if (!(r0_norm > 0.0) || !std::isfinite(r0_norm)) {
    report.finite = std::isfinite(r0_norm);
    return report;
  }
  const auto r = static_cast<std::size_t>(restart);
  Eigen::MatrixXd hess = Eigen::MatrixXd::Zero(restart + 1, restart);
  std::vector<double> cs(r), sn(r), g(r + 1);
  std::vector<double> h(r + 1);
  int iters = 0;
  while (true) {
    // One cycle from v_0 = r / beta.
    ex.for_chunks(static_cast<Index>(n), [&](Index begin, Index end) {
      v_[0].segment(begin, end - begin) /= beta;
    });
    std::fill(g.begin(), g.end(), 0.0);
    g[0] = beta;
    int k = 0;
    bool stop = false;
    while (k < restart) {
      ++iters;
      // w = M^-1 A v_k, orthogonalised against v_0..v_k.
      a(v_[static_cast<std::size_t>(k)].data(), t_.data());
      m.apply(t_.data(), w_.data());
      std::fill(h.begin(), h.end(), 0.0);
      double before = 0.0;
      double norm = orthogonalise(k + 1, w_, h, &before, ex);
      if (norm < 0.7 * before) norm = orthogonalise(k + 1, w_, h, nullptr, ex);
      h[static_cast<std::size_t>(k) + 1] = norm;
      const bool breakdown = !(norm > 0.0);
      if (!breakdown) {
        const double inv = 1.0 / norm;
        Eigen::VectorXd& next = v_[static_cast<std::size_t>(k) + 1];
        ex.for_chunks(static_cast<Index>(n), [&](Index begin, Index end) {
          next.segment(begin, end - begin) = inv * w_.segment(begin, end - begin);
        });
      }
      // Previous rotations, then the new one.
      for (int i = 0; i < k; ++i) {
        const auto ii = static_cast<std::size_t>(i);
        const double t = cs[ii] * h[ii] + sn[ii] * h[ii + 1];
        h[ii + 1] = -sn[ii] * h[ii] + cs[ii] * h[ii + 1];
        h[ii] = t;
      }
      const auto kk = static_cast<std::size_t>(k);
      const double denom = std::hypot(h[kk], h[kk + 1]);
      if (denom > 0.0) {
        cs[kk] = h[kk] / denom;
        sn[kk] = h[kk + 1] / denom;
      } else {
        cs[kk] = 1.0;
        sn[kk] = 0.0;
      }
      h[kk] = cs[kk] * h[kk] + sn[kk] * h[kk + 1];
      h[kk + 1] = 0.0;
      g[kk + 1] = -sn[kk] * g[kk];
      g[kk] = cs[kk] * g[kk];
      for (std::size_t i = 0; i <= kk; ++i) hess(static_cast<Eigen::Index>(i), k) = h[i];
      ++k;
      report.relative_residual = std::fabs(g[kk + 1]) / r0_norm;
      if (!std::isfinite(report.relative_residual)) {
        report.finite = false;
        report.iterations = iters;
        return report;
      }
      stop = breakdown || report.relative_residual < tolerance || iters >= max_iterations;
      if (stop) break;
    }
    // x += V y, H y = g (upper triangular k x k).
    Eigen::VectorXd y(k);
    for (int i = k - 1; i >= 0; --i) {
      double s = g[static_cast<std::size_t>(i)];
      for (int j = i + 1; j < k; ++j) s -= hess(i, j) * y[j];
      y[i] = hess(i, i) != 0.0 ? s / hess(i, i) : 0.0;
    }
    ex.for_chunks(static_cast<Index>(n), [&](Index begin, Index end) {
      auto xs = x.segment(begin, end - begin);
      for (int j = 0; j < k; ++j) xs.noalias() += y[j] * v_[static_cast<std::size_t>(j)].segment(begin, end - begin);
    });
    if (stop) break;
    // Restart: v_0 = M^-1 (b - A x).
    a(x.data(), t_.data());
    ex.for_chunks(static_cast<Index>(n), [&](Index begin, Index end) {
      t_.segment(begin, end - begin) = b.segment(begin, end - begin) - t_.segment(begin, end - begin);
    });
    m.apply(t_.data(), v_[0].data());
    beta = std::sqrt(dot(v_[0], v_[0], ex));
    if (!(beta > 0.0)) break;
    hess.setZero();
  }
  report.iterations = iters;
  report.finite = x.allFinite();
  return report;
}

}  // namespace rebay::euler2d
