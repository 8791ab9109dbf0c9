// Restarted GMRES with left preconditioning (Saad and Schultz, SIAM J. Sci. Stat. Comput. 7, 1986),
// replacing Eigen's Householder GMRES for the implicit system: the same iteration and stopping rule
// (relative preconditioned residual |M^-1 (b - A x)| / |M^-1 b| below the tolerance, x0 = 0), but
// the Arnoldi basis is orthogonalised by classical Gram-Schmidt with one reorthogonalisation when
// the norm drops below 0.7 of its value (Kahan-Parlett "twice is enough"), and every vector
// operation runs on the Executor. Reductions are summed per fixed chunk of kChunk entries and the
// chunk sums added in chunk order, so any thread count gives the same bits (executor.hpp).
// Eigen's version applies k Householder reflectors twice per iteration, serially, and zeroes an
// n x (restart + 1) matrix per solve.
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "euler2d/block_ilu.hpp"
#include "euler2d/executor.hpp"

namespace rebay::euler2d {

struct GmresReport {
  int iterations = 0;
  double relative_residual = 0.0;  // the estimate of the last iteration
  bool finite = true;
};

// y = A x for vectors of the system's length.
using LinearOperator = std::function<void(const double* x, double* y)>;

class Gmres {
 public:
  // Solves A x = b from x = 0; stops after max_iterations in all or when the relative
  // preconditioned residual is below tolerance.
  GmresReport solve(const LinearOperator& a, const BlockIlu0& m, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                    int max_iterations, int restart, double tolerance, const Executor& ex);

 private:
  double dot(const Eigen::VectorXd& p, const Eigen::VectorXd& q, const Executor& ex);
  // h[j] += v_j . w for j < k, w -= sum_j (v_j . w) v_j; returns |w| after (and before).
  double orthogonalise(int k, Eigen::VectorXd& w, std::vector<double>& h, double* norm_before,
                       const Executor& ex);

  std::vector<Eigen::VectorXd> v_;
  Eigen::VectorXd w_, t_;
  std::vector<double> partial_;
};

}  // namespace rebay::euler2d
