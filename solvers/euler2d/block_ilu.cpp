#include "euler2d/block_ilu.hpp"

#include <Eigen/LU>

namespace rebay::euler2d {

bool BlockIlu0::factorize_blocks(const BlockPattern& p, const std::vector<Block>& blocks) {
  pattern_ = &p;
  lu_ = blocks;
  const Index n = p.rows();
  diag_inv_.resize(n);
  std::vector<Index> where(n, kNone);  // block column -> position in the current row
  ok_ = true;
  for (Index i = 0; i < n; ++i) {
    for (Index q = p.row_ptr[i]; q < p.row_ptr[i + 1]; ++q) where[p.col[q]] = q;
    // Eliminate with the rows k < i (increasing k, as ILU(0) in natural order requires).
    for (Index q = p.row_ptr[i]; q < p.diag[i]; ++q) {
      const Index k = p.col[q];
      lu_[q] = lu_[q] * diag_inv_[k];  // L_ik = A_ik U_kk^-1
      const Block l = lu_[q];
      for (Index t = p.diag[k] + 1; t < p.row_ptr[k + 1]; ++t) {
        const Index pos = where[p.col[t]];
        if (pos != kNone) lu_[pos] -= l * lu_[t];
      }
    }
    diag_inv_[i] = lu_[p.diag[i]].inverse();
    if (!diag_inv_[i].allFinite()) {
      ok_ = false;
      diag_inv_[i].setIdentity();
    }
    for (Index q = p.row_ptr[i]; q < p.row_ptr[i + 1]; ++q) where[p.col[q]] = kNone;
  }
  return ok_;
}

Eigen::VectorXd BlockIlu0::solve(const Eigen::VectorXd& b) const {
  const BlockPattern& p = *pattern_;
  const Index n = p.rows();
  Eigen::VectorXd x(b.size());
  // Forward: y_i = b_i - sum_{k < i} L_ik y_k.
  for (Index i = 0; i < n; ++i) {
    State y = b.segment<4>(4 * i);
    for (Index q = p.row_ptr[i]; q < p.diag[i]; ++q) y.noalias() -= lu_[q] * x.segment<4>(4 * p.col[q]);
    x.segment<4>(4 * i) = y;
  }
  // Backward: x_i = U_ii^-1 (y_i - sum_{j > i} U_ij x_j).
  for (Index i = n - 1; i >= 0; --i) {
    State y = x.segment<4>(4 * i);
    for (Index q = p.diag[i] + 1; q < p.row_ptr[i + 1]; ++q) y.noalias() -= lu_[q] * x.segment<4>(4 * p.col[q]);
    x.segment<4>(4 * i) = diag_inv_[i] * y;
  }
  return x;
}

}  // namespace rebay::euler2d
