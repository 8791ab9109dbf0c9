// NewtonOperator: the exact (second-order) Jacobian of the pseudo-time system applied without
// forming it, (D + dR/dU) v ~ D v + (R(u + eps v) - R(u)) / eps, with R the full residual of the
// spatial operator at a frozen limiter (Jacobian-free Newton-Krylov; Knoll and Keyes, J. Comput.
// Phys. 193, 2004). Wrapped as an Eigen matrix-free operator like BlockOperator; Eigen's GMRES
// solves with it, preconditioned by the block ILU(0) of the first-order Jacobian. It removes the
// slow tail of the defect-correction iteration (first-order Jacobian, second-order residual).
// eps = sqrt(machine epsilon) (1 + |u|) / |v| (the usual choice, ibid. section 2.2); the norms are
// sums over fixed chunks added in chunk order and the residual is deterministic, so any thread count gives the
// same bits.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "euler2d/executor.hpp"
#include "euler2d/residual.hpp"

namespace rebay::euler2d {
class NewtonOperator;
class PermutedNewtonOperator;
}

namespace Eigen::internal {
template <>
struct traits<rebay::euler2d::NewtonOperator> : public traits<Eigen::SparseMatrix<double>> {};
template <>
struct traits<rebay::euler2d::PermutedNewtonOperator> : public traits<Eigen::SparseMatrix<double>> {};
}  // namespace Eigen::internal

namespace rebay::euler2d {

class NewtonOperator : public Eigen::EigenBase<NewtonOperator> {
 public:
  using Scalar = double;
  using RealScalar = double;
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic, IsRowMajor = false };

  // u: conservative state, r0 = R(u) at this operator state, diag[i] = |C_i| / dt_i.
  NewtonOperator(SpatialOperator* op, const std::vector<State>* u, const std::vector<State>* r0,
                 const std::vector<double>* diag, int order, double gamma, const Executor* ex);

  Eigen::Index rows() const { return 4 * static_cast<Eigen::Index>(u_->size()); }
  Eigen::Index cols() const { return rows(); }

  template <class Rhs>
  Eigen::Product<NewtonOperator, Rhs, Eigen::AliasFreeProduct> operator*(const Eigen::MatrixBase<Rhs>& x) const {
    return Eigen::Product<NewtonOperator, Rhs, Eigen::AliasFreeProduct>(*this, x.derived());
  }

  // y = (D + J) x; false if a perturbed state was not physical even at a reduced eps.
  void multiply(const double* x, double* y) const;
  // Residual evaluations so far.
  int evaluations() const { return evaluations_; }
  const Executor* executor() const { return ex_; }

 private:
  SpatialOperator* op_;
  const std::vector<State>* u_;
  const std::vector<State>* r0_;
  const std::vector<double>* diag_;
  int order_;
  double gamma_;
  const Executor* ex_;
  double u_norm_ = 0.0;
  mutable std::vector<State> w_, r_;
  mutable int evaluations_ = 0;
};

// The same operator on vectors numbered otherwise: entry block k is vertex new2old[k] (the
// implicit system's elimination order, implicit_system.hpp). xo, yo: scratch of 4 x vertices.
class PermutedNewtonOperator : public Eigen::EigenBase<PermutedNewtonOperator> {
 public:
  using Scalar = double;
  using RealScalar = double;
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic, IsRowMajor = false };

  PermutedNewtonOperator() = default;
  PermutedNewtonOperator(const NewtonOperator* a, const std::vector<rebay::Index>* new2old, std::vector<double>* xo,
                         std::vector<double>* yo)
      : a_(a), new2old_(new2old), xo_(xo), yo_(yo) {}
  Eigen::Index rows() const { return a_->rows(); }
  Eigen::Index cols() const { return rows(); }
  template <class Rhs>
  Eigen::Product<PermutedNewtonOperator, Rhs, Eigen::AliasFreeProduct> operator*(const Eigen::MatrixBase<Rhs>& x) const {
    return Eigen::Product<PermutedNewtonOperator, Rhs, Eigen::AliasFreeProduct>(*this, x.derived());
  }
  void multiply(const double* x, double* y) const;

 private:
  const NewtonOperator* a_ = nullptr;
  const std::vector<rebay::Index>* new2old_ = nullptr;
  std::vector<double>* xo_ = nullptr;
  std::vector<double>* yo_ = nullptr;
};

}  // namespace rebay::euler2d

namespace Eigen::internal {

template <class Rhs>
struct generic_product_impl<rebay::euler2d::PermutedNewtonOperator, Rhs, SparseShape, DenseShape, GemvProduct>
    : generic_product_impl_base<rebay::euler2d::PermutedNewtonOperator, Rhs,
                                generic_product_impl<rebay::euler2d::PermutedNewtonOperator, Rhs>> {
  using Scalar = typename Product<rebay::euler2d::PermutedNewtonOperator, Rhs>::Scalar;
  template <class Dest>
  static void scaleAndAddTo(Dest& dst, const rebay::euler2d::PermutedNewtonOperator& a, const Rhs& rhs,
                            const Scalar& alpha) {
    const Eigen::Ref<const Eigen::VectorXd> x(rhs);
    Eigen::VectorXd y(a.rows());
    a.multiply(x.data(), y.data());
    dst.noalias() += alpha * y;
  }
};

template <class Rhs>
struct generic_product_impl<rebay::euler2d::NewtonOperator, Rhs, SparseShape, DenseShape, GemvProduct>
    : generic_product_impl_base<rebay::euler2d::NewtonOperator, Rhs,
                                generic_product_impl<rebay::euler2d::NewtonOperator, Rhs>> {
  using Scalar = typename Product<rebay::euler2d::NewtonOperator, Rhs>::Scalar;
  template <class Dest>
  static void scaleAndAddTo(Dest& dst, const rebay::euler2d::NewtonOperator& a, const Rhs& rhs, const Scalar& alpha) {
    const Eigen::Ref<const Eigen::VectorXd> x(rhs);
    Eigen::VectorXd y(a.rows());
    a.multiply(x.data(), y.data());
    dst.noalias() += alpha * y;
  }
};

}  // namespace Eigen::internal
