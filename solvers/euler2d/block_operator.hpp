// BlockOperator: y = A x for a matrix stored as 4x4 blocks in block CSR (BlockPattern), wrapped as
// an Eigen matrix-free operator (Eigen's "matrix-free solvers" pattern) so that Eigen's BiCGSTAB and
// GMRES iterate on the block matrix directly, with no scalar copy. The product runs over block rows
// on the Executor; each output row is one fixed-order sum, so any thread count gives the same bits.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "euler2d/block_ilu.hpp"
#include "euler2d/executor.hpp"

namespace rebay::euler2d {
class BlockOperator;
}

namespace Eigen::internal {
template <>
struct traits<rebay::euler2d::BlockOperator> : public traits<Eigen::SparseMatrix<double>> {};
}  // namespace Eigen::internal

namespace rebay::euler2d {

class BlockOperator : public Eigen::EigenBase<BlockOperator> {
 public:
  using Scalar = double;
  using RealScalar = double;
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic, IsRowMajor = false };

  BlockOperator() = default;
  BlockOperator(const BlockPattern* pattern, const std::vector<Block>* blocks, const Executor* ex)
      : pattern_(pattern), blocks_(blocks), ex_(ex) {}

  Eigen::Index rows() const { return 4 * static_cast<Eigen::Index>(pattern_->rows()); }
  Eigen::Index cols() const { return rows(); }

  template <class Rhs>
  Eigen::Product<BlockOperator, Rhs, Eigen::AliasFreeProduct> operator*(const Eigen::MatrixBase<Rhs>& x) const {
    return Eigen::Product<BlockOperator, Rhs, Eigen::AliasFreeProduct>(*this, x.derived());
  }

  // y = A x (y and x of length rows(), not aliased).
  void multiply(const double* x, double* y) const;

 private:
  const BlockPattern* pattern_ = nullptr;
  const std::vector<Block>* blocks_ = nullptr;
  const Executor* ex_ = nullptr;
};

}  // namespace rebay::euler2d

namespace Eigen::internal {

template <class Rhs>
struct generic_product_impl<rebay::euler2d::BlockOperator, Rhs, SparseShape, DenseShape, GemvProduct>
    : generic_product_impl_base<rebay::euler2d::BlockOperator, Rhs,
                                generic_product_impl<rebay::euler2d::BlockOperator, Rhs>> {
  using Scalar = typename Product<rebay::euler2d::BlockOperator, Rhs>::Scalar;
  template <class Dest>
  static void scaleAndAddTo(Dest& dst, const rebay::euler2d::BlockOperator& a, const Rhs& rhs, const Scalar& alpha) {
    const Eigen::Ref<const Eigen::VectorXd> x(rhs);
    Eigen::VectorXd y(a.rows());
    a.multiply(x.data(), y.data());
    dst.noalias() += alpha * y;
  }
};

}  // namespace Eigen::internal
