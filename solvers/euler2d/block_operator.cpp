#include "euler2d/block_operator.hpp"

namespace rebay::euler2d {

void BlockOperator::multiply(const double* x, double* y) const {
  const BlockPattern& p = *pattern_;
  const Block* b = blocks_->data();
  ex_->for_chunks(p.rows(), [&](Index begin, Index end) {
    for (Index r = begin; r < end; ++r) {
      State s = State::Zero();
      for (Index q = p.row_ptr[r]; q < p.row_ptr[r + 1]; ++q)
        s.noalias() += b[q] * Eigen::Map<const State>(x + 4 * static_cast<std::ptrdiff_t>(p.col[q]));
      Eigen::Map<State>(y + 4 * static_cast<std::ptrdiff_t>(r)) = s;
    }
  });
}

}  // namespace rebay::euler2d
