// Block ILU(0): incomplete LU factorisation with no fill on a 4x4-block sparse matrix, the
// preconditioner SU2 uses for its implicit Euler solver. Eigen offers a scalar ILUT
// (IncompleteLUT), but on these block systems its factorisation costs tens of times the rest of an
// iteration; this one keeps the block pattern of the edge graph and factors in O(blocks x degree).
//
// The class is usable as the Preconditioner of Eigen's iterative solvers (Eigen::BiCGSTAB): the
// owner calls factorize_blocks() before solver.compute(); compute()/analyzePattern()/factorize()
// called by Eigen do nothing.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "core/types.hpp"
#include "euler2d/gas_state.hpp"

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
  // Factors the blocks (same layout as pattern.col). Returns false on a singular pivot block.
  bool factorize_blocks(const BlockPattern& pattern, const std::vector<Block>& blocks);
  // x = (LU)^-1 b.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

  // Eigen preconditioner interface.
  template <class MatrixType> BlockIlu0& analyzePattern(const MatrixType&) { return *this; }
  template <class MatrixType> BlockIlu0& factorize(const MatrixType&) { return *this; }
  template <class MatrixType> BlockIlu0& compute(const MatrixType&) { return *this; }
  Eigen::ComputationInfo info() const { return ok_ ? Eigen::Success : Eigen::NumericalIssue; }

 private:
  const BlockPattern* pattern_ = nullptr;
  std::vector<Block> lu_;        // L (strictly lower, unit diagonal implied) and U off-diagonal
  std::vector<Block> diag_inv_;  // inverse of U's diagonal blocks
  bool ok_ = false;
};

}  // namespace rebay::euler2d
