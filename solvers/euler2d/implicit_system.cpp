#include "euler2d/implicit_system.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <unsupported/Eigen/IterativeSolvers>

#include "core/error.hpp"
#include "euler2d/block_ilu.hpp"
#include "euler2d/block_operator.hpp"
#include "euler2d/flux_jacobian.hpp"
#include "euler2d/renumbering.hpp"

namespace rebay::euler2d {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

struct ImplicitSystem::Impl {
  BlockPattern pattern;
  std::vector<Block> blocks;            // the Jacobian, block CSR over pattern
  std::vector<Index> pos_ab, pos_ba;    // per edge: block (a, b) and (b, a)
  BlockOperator op;                     // the block matrix as an Eigen operator
  SparseMatrix a;                       // scalar CSR copy, only for the ilut preconditioner
  bool scalar_pattern = false;
  std::vector<Index> new2old, old2new;  // system row k = vertex new2old[k] (elimination order)
  DomainOrdering ordering;              // the ILU's: the identity, with the domains' bounds
  bool ordered = false;                 // the preconditioners have it
  Eigen::GMRES<BlockOperator, BlockIlu0> gmres_ilu0;
  Eigen::GMRES<PermutedNewtonOperator, BlockIlu0> gmres_newton;
  Eigen::BiCGSTAB<BlockOperator, BlockIlu0> bicgstab_ilu0;
  Eigen::BiCGSTAB<SparseMatrix, Eigen::IncompleteLUT<double, int>> bicgstab_ilut;
  Eigen::VectorXd x, b;
  mutable std::vector<double> xo, yo;  // the Newton operator's vectors in the vertex numbering
  void to_system(const std::vector<State>& rhs);  // b = rhs in the system's numbering
  void from_system(std::vector<State>& du) const;  // du = x in the vertex numbering
};

ImplicitSystem::ImplicitSystem() : impl_(std::make_unique<Impl>()) {}
ImplicitSystem::~ImplicitSystem() = default;
ImplicitSystem::ImplicitSystem(ImplicitSystem&&) noexcept = default;
ImplicitSystem& ImplicitSystem::operator=(ImplicitSystem&&) noexcept = default;

const BlockPattern& ImplicitSystem::pattern() const { return impl_->pattern; }
const std::vector<Block>& ImplicitSystem::blocks() const { return impl_->blocks; }
const DomainOrdering& ImplicitSystem::ordering() const { return impl_->ordering; }

void ImplicitSystem::setup(const DualMesh& d) {
  Impl& m = *impl_;
  const Index nv = d.num_vertices, ne = d.num_edges();
  // The system is numbered in the ILU's elimination order (block_ilu.hpp): block row k is vertex
  // new2old[k]. The mesher's insertion order scatters a vertex's neighbours over the arrays; in this
  // order (reverse Cuthill-McKee by domain) the mat-vec's and the sweeps' gathers stay local, and
  // the ILU needs no permutation of its own. Vectors are permuted in solve() / solve_newton().
  const VertexAdjacency g = vertex_adjacency(d);
  const DomainOrdering order = two_domain_ordering(g.offset, g.adj);
  m.new2old = order.new2old;
  m.old2new.assign(static_cast<std::size_t>(nv), kNone);
  for (Index k = 0; k < nv; ++k) m.old2new[m.new2old[k]] = k;
  BlockPattern& p = m.pattern;
  p.row_ptr.assign(static_cast<std::size_t>(nv) + 1, 0);
  p.col.clear();
  p.diag.resize(nv);
  std::vector<Index> row;
  for (Index k = 0; k < nv; ++k) {
    const Index v = m.new2old[k];
    row.assign(1, k);
    for (Index q = g.offset[v]; q < g.offset[v + 1]; ++q) row.push_back(m.old2new[g.adj[q]]);
    std::sort(row.begin(), row.end());
    p.diag[k] = p.row_ptr[k] + static_cast<Index>(std::lower_bound(row.begin(), row.end(), k) - row.begin());
    p.col.insert(p.col.end(), row.begin(), row.end());
    p.row_ptr[k + 1] = static_cast<Index>(p.col.size());
  }
  auto position = [&](Index r, Index c) {
    return static_cast<Index>(std::lower_bound(p.col.begin() + p.row_ptr[r], p.col.begin() + p.row_ptr[r + 1], c) -
                              p.col.begin());
  };
  m.pos_ab.resize(ne);
  m.pos_ba.resize(ne);
  for (Index e = 0; e < ne; ++e) {
    const Index a = m.old2new[d.edge2vert[2 * e]], b = m.old2new[d.edge2vert[2 * e + 1]];
    m.pos_ab[e] = position(a, b);
    m.pos_ba[e] = position(b, a);
  }
  m.blocks.assign(p.col.size(), Block::Zero());
  m.ordering.new2old.resize(static_cast<std::size_t>(nv));
  std::iota(m.ordering.new2old.begin(), m.ordering.new2old.end(), Index{0});
  m.ordering.a_end = order.a_end;
  m.ordering.b_end = order.b_end;
  m.ordered = false;

  m.scalar_pattern = false;
  const int n = 4 * nv;
  m.x.setZero(n);
  m.b.setZero(n);
}

void ImplicitSystem::Impl::to_system(const std::vector<State>& rhs) {
  const auto nv = static_cast<Index>(rhs.size());
  for (Index k = 0; k < nv; ++k) b.segment<4>(4 * k) = rhs[static_cast<std::size_t>(new2old[k])];
}

void ImplicitSystem::Impl::from_system(std::vector<State>& du) const {
  const auto nv = static_cast<Index>(new2old.size());
  du.resize(static_cast<std::size_t>(nv));
  for (Index k = 0; k < nv; ++k) du[static_cast<std::size_t>(new2old[k])] = x.segment<4>(4 * k);
}

namespace {

// The scalar CSR pattern of the block matrix (row 4r+k holds columns 4c..4c+3 of each block column c
// of block row r), for Eigen's IncompleteLUT.
void build_scalar_pattern(const BlockPattern& p, SparseMatrix& a) {
  const Index nv = p.rows();
  const int n = 4 * nv;
  a = SparseMatrix(n, n);
  Eigen::VectorXi per_row(n);
  for (Index v = 0; v < nv; ++v)
    for (int k = 0; k < 4; ++k) per_row[4 * v + k] = 4 * (p.row_ptr[v + 1] - p.row_ptr[v]);
  a.reserve(per_row);
  for (Index v = 0; v < nv; ++v)
    for (int k = 0; k < 4; ++k)
      for (Index q = p.row_ptr[v]; q < p.row_ptr[v + 1]; ++q)
        for (int l = 0; l < 4; ++l) a.insert(4 * v + k, 4 * p.col[q] + l) = 0.0;
  a.makeCompressed();
}

}  // namespace

void ImplicitSystem::assemble(const DualMesh& d, const SpatialOperator& op, const std::vector<State>& u,
                              const std::vector<State>& w, const std::vector<double>& diag,
                              const Executor& ex) {
  Impl& m = *impl_;
  const FluxParams& fp = op.flux_params();
  const FluxScheme scheme = op.scheme();
  // Off-diagonal blocks: R_a += F_e, R_b -= F_e, so dR_a/dU_b = dF/dU_r and dR_b/dU_a = -dF/dU_l.
  ex.for_chunks(d.num_edges(), [&](Index begin, Index end) {
    Block dl, dr;
    for (Index e = begin; e < end; ++e) {
      const Index a = d.edge2vert[2 * e], b = d.edge2vert[2 * e + 1];
      numerical_flux_jacobians(scheme, u[a], u[b], w[a], w[b], d.edge_normal[e], fp, dl, dr);
      m.blocks[m.pos_ab[e]] = dr;
      m.blocks[m.pos_ba[e]] = -dl;
    }
  });
  // Diagonal blocks: dR_i/dU_i = -(sum of the off-diagonal blocks of column i) + boundary terms
  // + |C_i|/dt_i I; gathered per vertex in edge order. Then the scalar copy of the block row.
  const BlockPattern& p = m.pattern;
  ex.for_chunks(d.num_vertices, [&](Index begin, Index end) {
    for (Index row = begin; row < end; ++row) {
      const Index v = m.new2old[row];
      Block sum = diag[v] * Block::Identity();
      for (Index k = d.vert2edge_offset[v]; k < d.vert2edge_offset[v + 1]; ++k) {
        const Index e = d.vert2edge[k];
        sum -= m.blocks[d.edge2vert[2 * e] == v ? m.pos_ba[e] : m.pos_ab[e]];
      }
      for (Index k = d.vert2bface_offset[v]; k < d.vert2bface_offset[v + 1]; ++k) {
        const Index f = d.vert2bface[k];
        sum += boundary_flux_jacobian(op.bface_kind()[f], u[v], w[v], op.outside_state(f), d.bface_normal[f],
                                      fp.gamma);
      }
      m.blocks[p.diag[row]] = sum;
    }
  });
  m.op = BlockOperator(&m.pattern, &m.blocks, &ex);
  if (!m.ordered) {
    m.gmres_ilu0.preconditioner().set_ordering(m.pattern, m.ordering, &ex);
    m.gmres_newton.preconditioner().set_ordering(m.pattern, m.ordering, &ex);
    m.bicgstab_ilu0.preconditioner().set_ordering(m.pattern, m.ordering, &ex);
    m.ordered = true;
  }
  if (!needs_scalar_copy_) return;
  if (!m.scalar_pattern) {
    build_scalar_pattern(p, m.a);
    m.scalar_pattern = true;
  }
  ex.for_chunks(d.num_vertices, [&](Index begin, Index end) {
    for (Index v = begin; v < end; ++v)
      for (int k = 0; k < 4; ++k) {
        double* out = m.a.valuePtr() + m.a.outerIndexPtr()[4 * v + k];
        for (Index q = p.row_ptr[v]; q < p.row_ptr[v + 1]; ++q)
          for (int l = 0; l < 4; ++l) *out++ = m.blocks[q](k, l);
      }
  });
}

LinearSolveReport ImplicitSystem::solve(const std::vector<State>& rhs, std::vector<State>& du,
                                        const EulerOptions& o) {
  Impl& m = *impl_;
  m.to_system(rhs);
  LinearSolveReport report;
  auto run = [&](auto& solver, const auto& matrix) {
    solver.setMaxIterations(o.linear_max_iterations);
    solver.setTolerance(o.linear_tolerance);
    solver.compute(matrix);
    if (solver.info() != Eigen::Success) {
      report.finite = false;
      return;
    }
    m.x = solver.solve(m.b);
    report.iterations = static_cast<int>(solver.iterations());
    report.relative_residual = solver.error();
    report.finite = m.x.allFinite();
  };
  if (o.preconditioner == Preconditioner::block_ilu0) {
    if (o.linear_solver == LinearSolver::gmres) {
      m.gmres_ilu0.preconditioner().factorize_blocks(m.pattern, m.blocks);
      m.gmres_ilu0.set_restart(std::min(o.gmres_restart, o.linear_max_iterations));
      run(m.gmres_ilu0, m.op);
    } else {
      m.bicgstab_ilu0.preconditioner().factorize_blocks(m.pattern, m.blocks);
      run(m.bicgstab_ilu0, m.op);
    }
  } else {
    m.bicgstab_ilut.preconditioner().setDroptol(o.ilut_drop_tolerance);
    m.bicgstab_ilut.preconditioner().setFillfactor(o.ilut_fill_factor);
    REBAY_CHECK(m.scalar_pattern, "euler2d: the ilut preconditioner needs set_scalar_copy(true) before assemble()");
    run(m.bicgstab_ilut, m.a);
  }
  if (!report.finite) return report;
  m.from_system(du);
  return report;
}

}  // namespace rebay::euler2d

namespace rebay::euler2d {

LinearSolveReport ImplicitSystem::solve_newton(const NewtonOperator& a, const std::vector<State>& rhs,
                                               std::vector<State>& du, const EulerOptions& o) {
  Impl& m = *impl_;
  m.to_system(rhs);
  LinearSolveReport report;
  auto& solver = m.gmres_newton;
  solver.preconditioner().factorize_blocks(m.pattern, m.blocks);
  solver.set_restart(o.newton_max_iterations);
  solver.setMaxIterations(o.newton_max_iterations);
  solver.setTolerance(o.newton_tolerance);
  const PermutedNewtonOperator pa(&a, &m.new2old, &m.xo, &m.yo);
  solver.compute(pa);
  if (solver.info() != Eigen::Success) {
    report.finite = false;
    return report;
  }
  m.x = solver.solve(m.b);
  report.iterations = static_cast<int>(solver.iterations());
  report.relative_residual = solver.error();
  report.finite = m.x.allFinite();
  if (!report.finite) return report;
  m.from_system(du);
  return report;
}

}  // namespace rebay::euler2d
