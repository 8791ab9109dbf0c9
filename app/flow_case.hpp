// The flow side of a case for `rebay solve` and `rebay run`: the validated case sections turned into
// the Euler solver's options and boundary conditions, the solution's point arrays for the writers,
// the sensors the estimators read, history.csv, and Ctrl-C handling.
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "adapt/estimator_fields.hpp"
#include "config/case_config.hpp"
#include "euler2d/euler_solver.hpp"
#include "mesh/mesh_fields.hpp"

namespace rebay::app {

euler2d::EulerOptions euler_options(const CaseConfig& config);
euler2d::BoundaryConditions boundary_conditions(const CaseConfig& config);

// The point arrays of output.fields (density, velocity, pressure, mach, entropy, ...), scaled to the
// dimensional free stream if [flow] gives one.
void add_solution_fields(MeshFields& fields, const std::vector<euler2d::State>& primitive, const CaseConfig& config);

// The nodal values of a solution field by name (known_solution_fields(), velocity as its magnitude),
// non-dimensional.
std::vector<double> solution_field(const std::vector<euler2d::State>& primitive, const std::string& name,
                                   const euler2d::EulerOptions& options);

// Sensors (every known sensor) and their free-stream scales, for the estimators.
std::shared_ptr<SolutionSnapshot> solution_snapshot(const Mesh2& mesh, const std::vector<euler2d::State>& primitive,
                                                    const euler2d::EulerOptions& options);

// history.csv of one solve: iteration, residuals per equation, CL, CD, CM, CFL, seconds.
void write_solver_history(const std::filesystem::path& path, const std::vector<euler2d::IterationRecord>& history);

// Ctrl-C: the first SIGINT sets the flag (the loops stop at the next check, after the file being
// written is complete); a second one terminates at once.
void install_interrupt_handler();
bool interrupted();

// One-line progress text of a solver iteration.
std::string iteration_text(const euler2d::IterationRecord& r);

}  // namespace rebay::app

namespace rebay::app {

// Runs solver.solve() with a progress line on a terminal ("<label>: iteration ...") and, when stdout
// is not a terminal, a plain log line every `log_every` iterations (0: none). Stops on Ctrl-C.
euler2d::SolveReport run_solver(euler2d::EulerSolver& solver, const std::string& label, int log_every = 100);

}  // namespace rebay::app

namespace rebay::app {

// PNG of the mesh over output.preview_field (output.preview_view, output.preview_width).
void write_solution_preview(const std::filesystem::path& path, const Mesh2& mesh,
                            const std::vector<euler2d::State>& primitive, const CaseConfig& config,
                            const std::string& title);

}  // namespace rebay::app
