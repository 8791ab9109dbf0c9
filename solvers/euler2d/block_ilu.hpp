// Block ILU(0): incomplete LU factorisation with no fill on a 4x4-block sparse matrix, the
// preconditioner SU2 uses for its implicit Euler solver. Eigen offers a scalar ILUT
// (IncompleteLUT), but on these block systems its factorisation costs tens of times the rest of an
// iteration; this one keeps the block pattern of the edge graph and factors in O(blocks x degree).
//
// Elimination order: set_ordering() gives the order of the block rows (a DomainOrdering,
// renumbering.hpp: reverse Cuthill-McKee split into two uncoupled domains and their separator).
// ILU(0) depends strongly on it: in the mesher's insertion order the preconditioner is much weaker
// (bench_euler at 2e4 points: 102 outer iterations against 65 in RCM order). The two domains are
// factored and swept as two tasks on the Executor, then the separator rows; every row is computed
// by the same operations in the same order whatever the thread count, so the bits do not depend on
// it. Without set_ordering(): the natural order, serial. Factored in double, swept with float
// copies of the off-diagonal factors, L and U stored apart (one stream per sweep).
//
// The class is usable as the Preconditioner of Eigen's iterative solvers (Eigen::BiCGSTAB): the
// owner calls factorize_blocks() before solver.compute(); compute()/analyzePattern()/factorize()
// called by Eigen do nothing.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "core/types.hpp"
#include "euler2d/executor.hpp"
#include "euler2d/gas_state.hpp"
#include "euler2d/renumbering.hpp"

namespace rebay::euler2d {

// Block compressed-row pattern: block row r holds block columns col[row_ptr[r] .. row_ptr[r+1]),
// sorted, including the diagonal at diag[r].
struct BlockPattern {
  std::vector<Index> row_ptr, col, diag;
  Index rows() const { return static_cast<Index>(row_ptr.size()) - 1; }
};

class BlockIlu0 {
 public:
  BlockIlu0() = default;
  // The elimination order for matrices of `pattern` (ordering.new2old: new row k = block row
  // new2old[k]; rows [0, a_end) and [a_end, b_end) must not be coupled). ex may be null (serial).
  void set_ordering(const BlockPattern& pattern, const DomainOrdering& ordering, const Executor* ex);
  // Factors the blocks (same layout as pattern.col). Returns false on a singular pivot block.
  bool factorize_blocks(const BlockPattern& pattern, const std::vector<Block>& blocks);
  // x = (LU)^-1 b, in the numbering of the pattern.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  void apply(const double* b, double* x) const;

  // Eigen preconditioner interface.
  template <class MatrixType> BlockIlu0& analyzePattern(const MatrixType&) { return *this; }
  template <class MatrixType> BlockIlu0& factorize(const MatrixType&) { return *this; }
  template <class MatrixType> BlockIlu0& compute(const MatrixType&) { return *this; }
  Eigen::ComputationInfo info() const { return ok_ ? Eigen::Success : Eigen::NumericalIssue; }

 private:
  void factor_rows(Index begin, Index end, std::vector<Index>& where);
  void forward_rows(Index begin, Index end, const double* b) const;
  void backward_rows(Index begin, Index end, double* x) const;

  const BlockPattern* source_ = nullptr;  // the pattern the ordering was made for
  const Executor* ex_ = nullptr;
  BlockPattern perm_;                     // the pattern in elimination order
  std::vector<Index> src_;                // perm_ position -> source pattern position
  std::vector<Index> new2old_;
  Index a_end_ = 0, b_end_ = 0;
  std::vector<Block> lu_;        // L (strictly lower, unit diagonal implied) and U off-diagonal
  std::vector<Block> diag_inv_;  // inverse of U's diagonal blocks
  // The off-diagonal factors as the sweeps read them, in single precision and in two arrays, L's
  // blocks row by row (the forward sweep's one stream) and U's (the backward sweep's, with
  // diag_inv_): the sweeps are bound by memory bandwidth
  // (every block read once per apply), and float halves it; the preconditioner stays a fixed linear
  // operator, its rounding far below the incompleteness of ILU(0).
  std::vector<Index> lower_ptr_, lower_col_, upper_ptr_, upper_col_;
  std::vector<Eigen::Matrix4f> lower_f_, upper_f_;
  std::vector<char> bad_;        // per row: singular pivot
  mutable Eigen::VectorXd z_;    // the sweeps' vector in elimination order
  bool ok_ = false;
};

}  // namespace rebay::euler2d
