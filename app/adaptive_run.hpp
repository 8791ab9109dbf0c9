// The adaptive cycle of `rebay run` (issue 6), written like deal.II step-6's run(): one named function
// per step, and a loop that calls them in order.
//
//   make_initial_mesh()              the [size] field of the case, Rebay's mesher
//   for each cycle:
//     solve()                        Euler solve, restarted from the transferred solution
//     estimate()                     the estimator (a size-field provider) on this solution
//     adapt()                        the next mesh: local re-insertion, or from scratch (--regenerate)
//     write_outputs()                cycle_NNN.vtu, cycle_NNN.png, the .pvd, history.csv, summary.json
//     transfer()                     the solution onto the next mesh
//   finish()                         the convergence plot, the final summary
//
// Ctrl-C stops at the next check (every solver iteration, between steps); the file being written is
// completed first (all outputs go through atomic_file), and the cycles already written stay valid.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "adapt/estimator_fields.hpp"
#include "adapt/local_adapt.hpp"
#include "adapt/mesh_change.hpp"
#include "config/case_config.hpp"
#include "euler2d/euler_solver.hpp"
#include "rebay/boundary_triangulation.hpp"
#include "size/registry.hpp"
#include "vtk/pvd_writer.hpp"

namespace rebay::app {

struct RunArgs {
  std::string input;
  std::string output;
  std::vector<std::string> overrides;
  int cycles = -1;          // -1: adaptation.cycles
  bool regenerate = false;  // also adaptation.regenerate
  bool resume = false;
};

// One row of history.csv.
struct CycleRecord {
  int cycle = 0;
  Index points = 0, triangles = 0;
  double kept_fraction = 0.0;   // old triangles present unchanged (0 for cycle 0)
  std::int64_t added = 0, removed = 0;
  double mesh_seconds = 0.0, solve_seconds = 0.0, estimate_seconds = 0.0, transfer_seconds = 0.0;
  int iterations = 0;
  double residual = 0.0, orders = 0.0;
  double cl = 0.0, cd = 0.0, cm = 0.0;
  double entropy_l2 = 0.0;      // sqrt(int s^2 / area), s the entropy deviation: spurious in smooth flow
  double target_points = 0.0;   // N the estimate of the previous cycle asked for (0 for cycle 0)
  double time = 0.0;            // unsteady: physical time reached
  double min_sigma = 0.0;
  bool adapted = false;               // the mesh came from local re-insertion (not from scratch)
  double mesh_cpu_seconds = 0.0;      // CPU time of making this cycle's mesh (adapt or regenerate)
  double regenerate_seconds = 0.0;    // a regeneration to the same size field (wall, CPU)
  double regenerate_cpu_seconds = 0.0;
  double target_within_10pct = 0.0;   // previous mesh's points where this mesh's h is within 10% of theirs
};

class AdaptiveRun {
 public:
  AdaptiveRun(CaseConfig config, const RunArgs& args);
  int run();

 private:
  void make_initial_mesh();
  void resume_from_outputs();
  void solve();
  void estimate();
  void adapt();
  void write_outputs();
  void transfer();
  void finish();

  void set_mesh(PlanarMesh planar, SizeFieldPtr size, double mesh_seconds);
  ParamTable estimator_table() const;
  bool unsteady() const;
  void log(const std::string& line) const;

  CaseConfig config_;
  RunArgs args_;
  std::filesystem::path out_dir_;
  int cycles_ = 0;
  bool regenerate_ = false;
  euler2d::EulerOptions options_;
  euler2d::BoundaryConditions bcs_;
  SizeFieldRegistry registry_;
  SizeFieldContext context_;
  PvdSeries pvd_;

  int cycle_ = 0;
  double time_ = 0.0;                 // unsteady: physical time at the start of the cycle
  PlanarMesh planar_;                 // the current triangulation (kept by local re-insertion)
  Mesh2 mesh_;
  SizeFieldPtr size_;                 // the field the current mesh was made for
  SizeFieldPtr initial_size_;         // the [size] field (adaptation.keep_initial_size)
  std::vector<std::uint8_t> status_;  // per point of mesh_: 0 kept, 1 added
  std::vector<euler2d::State> initial_;  // the transferred state (empty: free stream)
  std::unique_ptr<euler2d::EulerSolver> solver_;
  bool solve_stopped_ = false;

  std::shared_ptr<EstimateRecord> estimate_;
  SizeFieldPtr next_size_;
  PlanarMesh next_planar_;
  Mesh2 next_mesh_;
  MeshChange change_;                 // mesh_ -> next_mesh_
  double next_mesh_seconds_ = 0.0, next_mesh_cpu_seconds_ = 0.0;
  double next_regenerate_seconds_ = 0.0, next_regenerate_cpu_seconds_ = 0.0;
  bool next_adapted_ = false;
  double next_target_within_ = 0.0;
  AdaptStats adapt_stats_;

  CycleRecord record_;
  std::vector<CycleRecord> history_;
  double run_seconds_ = 0.0;
};

int run_adaptive(const RunArgs& args);

}  // namespace rebay::app
