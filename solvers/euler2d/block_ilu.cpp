#include "euler2d/block_ilu.hpp"

#include <algorithm>
#include <numeric>

#include <Eigen/LU>

namespace rebay::euler2d {

void BlockIlu0::set_ordering(const BlockPattern& p, const DomainOrdering& ordering, const Executor* ex) {
  const Index n = p.rows();
  source_ = &p;
  ex_ = ex;
  if (static_cast<Index>(ordering.new2old.size()) == n) {
    new2old_ = ordering.new2old;
    a_end_ = ordering.a_end;
    b_end_ = ordering.b_end;
  } else {
    new2old_.resize(static_cast<std::size_t>(n));
    std::iota(new2old_.begin(), new2old_.end(), Index{0});
    a_end_ = b_end_ = n;
  }
  std::vector<Index> old2new(static_cast<std::size_t>(n));
  for (Index k = 0; k < n; ++k) old2new[new2old_[k]] = k;
  perm_.row_ptr.assign(static_cast<std::size_t>(n) + 1, 0);
  perm_.col.clear();
  perm_.diag.resize(static_cast<std::size_t>(n));
  src_.clear();
  std::vector<std::pair<Index, Index>> row;  // (new column, source position)
  for (Index k = 0; k < n; ++k) {
    const Index r = new2old_[k];
    row.clear();
    for (Index q = p.row_ptr[r]; q < p.row_ptr[r + 1]; ++q) row.emplace_back(old2new[p.col[q]], q);
    std::sort(row.begin(), row.end());
    for (const auto& [c, q] : row) {
      if (c == k) perm_.diag[k] = static_cast<Index>(perm_.col.size());
      perm_.col.push_back(c);
      src_.push_back(q);
    }
    perm_.row_ptr[k + 1] = static_cast<Index>(perm_.col.size());
  }
  // The sweeps' layout: row k of L holds perm_ positions [row_ptr[k], diag[k]), row k of U the
  // positions (diag[k], row_ptr[k+1]).
  lower_ptr_.assign(static_cast<std::size_t>(n) + 1, 0);
  upper_ptr_.assign(static_cast<std::size_t>(n) + 1, 0);
  lower_col_.clear();
  upper_col_.clear();
  for (Index k = 0; k < n; ++k) {
    for (Index q = perm_.row_ptr[k]; q < perm_.diag[k]; ++q) lower_col_.push_back(perm_.col[q]);
    for (Index q = perm_.diag[k] + 1; q < perm_.row_ptr[k + 1]; ++q) upper_col_.push_back(perm_.col[q]);
    lower_ptr_[k + 1] = static_cast<Index>(lower_col_.size());
    upper_ptr_[k + 1] = static_cast<Index>(upper_col_.size());
  }
}

void BlockIlu0::factor_rows(Index begin, Index end, std::vector<Index>& where) {
  const BlockPattern& p = perm_;
  for (Index i = begin; i < end; ++i) {
    for (Index q = p.row_ptr[i]; q < p.row_ptr[i + 1]; ++q) where[p.col[q]] = q;
    // Eliminate with the rows k < i (increasing k, as ILU(0) requires).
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
    bad_[i] = diag_inv_[i].allFinite() ? 0 : 1;
    if (bad_[i]) diag_inv_[i].setIdentity();
    for (Index q = p.row_ptr[i]; q < p.row_ptr[i + 1]; ++q) where[p.col[q]] = kNone;
  }
}

bool BlockIlu0::factorize_blocks(const BlockPattern& p, const std::vector<Block>& blocks) {
  if (source_ != &p || static_cast<Index>(new2old_.size()) != p.rows()) set_ordering(p, DomainOrdering{}, ex_);
  const Index n = p.rows();
  lu_.resize(src_.size());
  diag_inv_.resize(static_cast<std::size_t>(n));
  bad_.assign(static_cast<std::size_t>(n), 0);
  auto gather = [&](Index begin, Index end) {
    for (Index q = begin; q < end; ++q) lu_[q] = blocks[src_[q]];
  };
  if (ex_ != nullptr) ex_->for_chunks(static_cast<Index>(src_.size()), gather);
  else gather(0, static_cast<Index>(src_.size()));
  // Domains A and B as two tasks (uncoupled), then the separator.
  auto domain = [&](Index d) {
    std::vector<Index> where(static_cast<std::size_t>(n), kNone);
    if (d == 0) factor_rows(0, a_end_, where);
    else factor_rows(a_end_, b_end_, where);
  };
  if (ex_ != nullptr) ex_->for_tasks(2, domain);
  else for (Index d = 0; d < 2; ++d) domain(d);
  std::vector<Index> where(static_cast<std::size_t>(n), kNone);
  factor_rows(b_end_, n, where);
  lower_f_.resize(lower_col_.size());
  upper_f_.resize(upper_col_.size());
  auto to_float = [&](Index begin, Index end) {
    for (Index k = begin; k < end; ++k) {
      Index l = lower_ptr_[k], u = upper_ptr_[k];
      for (Index q = perm_.row_ptr[k]; q < perm_.diag[k]; ++q) lower_f_[l++] = lu_[q].cast<float>();
      for (Index q = perm_.diag[k] + 1; q < perm_.row_ptr[k + 1]; ++q) upper_f_[u++] = lu_[q].cast<float>();
    }
  };
  if (ex_ != nullptr) ex_->for_chunks(n, to_float);
  else to_float(0, n);
  ok_ = std::find(bad_.begin(), bad_.end(), char{1}) == bad_.end();
  return ok_;
}

// Forward: z_i = b_{new2old i} - sum_{k < i} L_ik z_k.
void BlockIlu0::forward_rows(Index begin, Index end, const double* b) const {
  for (Index i = begin; i < end; ++i) {
    State y = Eigen::Map<const State>(b + 4 * static_cast<std::ptrdiff_t>(new2old_[i]));
    for (Index q = lower_ptr_[i]; q < lower_ptr_[i + 1]; ++q)
      y.noalias() -= lower_f_[q].cast<double>() * z_.segment<4>(4 * lower_col_[q]);
    z_.segment<4>(4 * i) = y;
  }
}

// Backward: z_i = U_ii^-1 (z_i - sum_{j > i} U_ij z_j); x_{new2old i} = z_i.
void BlockIlu0::backward_rows(Index begin, Index end, double* x) const {
  for (Index i = end - 1; i >= begin; --i) {
    State y = z_.segment<4>(4 * i);
    for (Index q = upper_ptr_[i]; q < upper_ptr_[i + 1]; ++q)
      y.noalias() -= upper_f_[q].cast<double>() * z_.segment<4>(4 * upper_col_[q]);
    const State v = diag_inv_[i] * y;
    z_.segment<4>(4 * i) = v;
    Eigen::Map<State>(x + 4 * static_cast<std::ptrdiff_t>(new2old_[i])) = v;
  }
}

void BlockIlu0::apply(const double* b, double* x) const {
  const Index n = perm_.rows();
  z_.resize(4 * static_cast<Eigen::Index>(n));
  auto forward = [&](Index d) {
    if (d == 0) forward_rows(0, a_end_, b);
    else forward_rows(a_end_, b_end_, b);
  };
  auto backward = [&](Index d) {
    if (d == 0) backward_rows(0, a_end_, x);
    else backward_rows(a_end_, b_end_, x);
  };
  if (ex_ != nullptr) ex_->for_tasks(2, forward);
  else for (Index d = 0; d < 2; ++d) forward(d);
  forward_rows(b_end_, n, b);
  backward_rows(b_end_, n, x);
  if (ex_ != nullptr) ex_->for_tasks(2, backward);
  else for (Index d = 0; d < 2; ++d) backward(d);
}

Eigen::VectorXd BlockIlu0::solve(const Eigen::VectorXd& b) const {
  Eigen::VectorXd x(b.size());
  apply(b.data(), x.data());
  return x;
}

}  // namespace rebay::euler2d
