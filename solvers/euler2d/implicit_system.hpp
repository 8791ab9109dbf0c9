// The linear system of one backward-Euler pseudo-time step,
//   (|C_i| / dt_i I + dR1/dU) dU = -R,
// with R the (second-order) residual and R1 the first-order residual, whose Jacobian is assembled
// in 4x4 blocks on the edge graph (block CSR) and solved by Eigen's GMRES or BiCGSTAB acting on the
// blocks directly (block_operator.hpp), preconditioned by block ILU(0) (or, on a scalar copy, by
// Eigen's IncompleteLUT).
// Off-diagonal blocks are written per edge (each block has one writer); a diagonal block is the
// negated sum of its column's off-diagonal blocks plus the boundary Jacobians and |C_i| / dt_i,
// gathered per vertex in a fixed order: deterministic for any thread count.
// The system's rows are numbered in the block ILU's elimination order (two_domain_ordering,
// renumbering.hpp), not the mesh's: the mat-vec's and the sweeps' gathers stay local and the ILU
// permutes nothing; rhs and du are in the mesh's numbering (permuted in solve()/solve_newton()).
#pragma once

#include <memory>
#include <vector>

#include "euler2d/block_ilu.hpp"
#include "euler2d/dual_mesh.hpp"
#include "euler2d/euler_options.hpp"
#include "euler2d/executor.hpp"
#include "euler2d/newton_operator.hpp"
#include "euler2d/residual.hpp"

namespace rebay::euler2d {

struct LinearSolveReport {
  int iterations = 0;
  double relative_residual = 0.0;
  bool finite = true;
};

class ImplicitSystem {
 public:
  ImplicitSystem();
  ~ImplicitSystem();
  ImplicitSystem(ImplicitSystem&&) noexcept;
  ImplicitSystem& operator=(ImplicitSystem&&) noexcept;

  void setup(const DualMesh& dual);
  // Keep a scalar CSR copy of the Jacobian (needed by the ilut preconditioner only).
  void set_scalar_copy(bool on) { needs_scalar_copy_ = on; }
  // u, w: conservative and primitive nodal states; diag[i] = |C_i| / dt_i.
  void assemble(const DualMesh& dual, const SpatialOperator& op, const std::vector<State>& u,
                const std::vector<State>& w, const std::vector<double>& diag, const Executor& ex);
  LinearSolveReport solve(const std::vector<State>& rhs, std::vector<State>& du,
                          const EulerOptions& options);
  // The same system with the exact Jacobian applied matrix-free (newton_operator.hpp), by GMRES
  // (newton_max_iterations, newton_tolerance) preconditioned by the block ILU(0) of the assembled
  // first-order system.
  LinearSolveReport solve_newton(const NewtonOperator& a, const std::vector<State>& rhs, std::vector<State>& du,
                                 const EulerOptions& options);

  // The assembled system and the ILU's elimination order (for the kernel benchmark).
  const BlockPattern& pattern() const;
  const std::vector<Block>& blocks() const;
  const DomainOrdering& ordering() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool needs_scalar_copy_ = false;
};

}  // namespace rebay::euler2d
