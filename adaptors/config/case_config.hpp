// A case directory: `case.toml` and the files it names. load_case() reads and validates the whole
// file before any work (unknown keys suggest the closest known one, wrong types and out-of-range
// values name the key, the line and what is allowed, missing files name the key and the path
// tried) and turns it into plain option structs. cases/README.md documents every key.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "mesh/domain.hpp"
#include "rebay/mesher.hpp"

namespace rebay {

struct OutputOptions {
  std::filesystem::path directory;        // absolute; default <case>/output
  std::vector<std::string> formats{"vtu"};  // vtu, su2, msh
  bool previews = true;                   // PNG previews where the command makes them
  // Solution point arrays written by `rebay solve` / `rebay run` (known_solution_fields()).
  std::vector<std::string> fields{"density", "velocity", "pressure", "mach", "entropy"};
  std::string preview_field = "mach";     // the colour map of the solution previews
  std::vector<double> preview_view;       // [xmin, ymin, xmax, ymax]; empty: the whole mesh
  int preview_width = 1200;               // pixels
};

// [flow]: the free stream. Non-dimensional scaling (solvers/euler2d/euler_options.hpp): rho_inf = 1,
// c_inf = 1, p_inf = 1/gamma; `density` and `pressure`, if given, are the dimensional free-stream
// values the written fields are scaled to (velocity by c_inf = sqrt(gamma p / rho)).
struct FlowOptions {
  bool present = false;            // the case has a [flow] section (needed by solve and run)
  double mach = 0.5;
  double alpha_deg = 0.0;
  double gamma = 1.4;
  double reference_length = 1.0;   // for CL, CD, CM
  Vec2 moment_center = Vec2(0.25, 0.0);
  double density = 0.0;            // dimensional rho_inf; 0 = non-dimensional output
  double pressure = 0.0;           // dimensional p_inf; 0 = non-dimensional output
};

// [boundary]: marker = "kind" or marker = { type = "kind", monitor = bool, vortex = bool }.
struct BoundaryConditionOption {
  std::string marker;
  std::string kind;      // a word of known_boundary_kinds()
  bool monitor = false;  // counted in the force coefficients (walls: true by default)
  bool vortex = false;   // far_field: point-vortex correction of the far-field state by the lift
};
struct BoundaryOptions {
  std::vector<BoundaryConditionOption> conditions;  // one per geometry marker (by marker name)
};

// [solver]: the Euler solver's settings; defaults equal euler2d::EulerOptions' (a test checks it).
struct SolverOptions {
  std::string flux = "roe";                      // roe | hllc | rusanov
  int order = 2;                                 // 1 | 2
  std::string limiter = "venkatakrishnan_wang";  // none | venkatakrishnan | venkatakrishnan_wang
  double limiter_k = 0.05;
  double entropy_fix = 0.1;
  std::string time = "implicit";                 // implicit | explicit | ssp_rk3
  double cfl = 5.0, cfl_max = 1000.0, cfl_ramp = 1.5, cfl_min = 0.5;
  int rk_stages = 4;
  int iterations = 2000;
  double tolerance = 6.0;                        // orders of density residual drop
  double absolute_tolerance = 0.0;
  double end_time = 0.0;                         // ssp_rk3
  double max_relative_update = 0.2;
  std::string preconditioner = "block_ilu0";     // block_ilu0 | ilut
  int linear_iterations = 25;
  double linear_tolerance = 1e-2;
  double freeze_limiter_orders = 2.0;
  int freeze_limiter_stall = 10;
  double divergence_orders = 5.0;
  int threads = 0;
};

// [adaptation]: the adaptive cycle (`rebay run`).
struct AdaptationOptions {
  bool present = false;
  int cycles = 5;                          // adaptations; cycle 0 is the initial mesh
  std::string estimator = "hessian";       // hessian | loehner | another registered size provider
  std::vector<std::string> sensors{"mach"};  // known_sensors()
  std::vector<double> complexity;          // target vertex count per adaptation (last repeats)
  std::vector<double> tolerance;           // or: target L^p interpolation error per adaptation
  double p = 1.0;                          // the L^p norm of the Hessian estimator
  double hmin = 0.0;                       // 0: none
  double hmax = 0.0;                       // 0: none
  double gradation = 0.3;                  // 0: off
  double coarsen_factor = 1.6;             // local re-insertion (framework/adapt/local_adapt.hpp)
  double split_factor = 1.1;               // below 2 / sqrt(3), which local_adapt's splitting needs
  double refine_limit = 4.0;               // loehner: h changes at most by this factor per cycle
  double loehner_epsilon = 0.05;           // loehner: noise filter of the indicator
  bool keep_initial_size = false;          // the estimate is at most the [size] field (never coarser)
  bool regenerate = false;                 // mesh each cycle from scratch instead of adapting
  std::string transfer = "interpolate";    // interpolate | conservative
  int iterations = 0;                      // solver iterations per cycle after the first (0: solver's)
  double solver_tolerance = 0.0;           // orders of every cycle but the last (0: solver.tolerance)
  int interval = 0;                        // unsteady: time steps between adaptations (0: end_time/cycles)
  double max_points = 2e6;                 // refuse an estimate predicting more vertices
  ParamTable estimator_params;             // [adaptation.estimator_params]: keys of another provider
};

struct CaseConfig {
  std::filesystem::path directory;  // the case directory (absolute)
  std::filesystem::path file;       // its case.toml
  std::string name;                 // [case] name, default: the directory's name
  int dimension = 2;
  ParamTable root;                  // the whole file, for sections read by other modules
  Domain domain;                    // [geometry], 2D
  ParamTable size;                  // [size]: a size-field table for the registry
  MesherOptions mesher;             // [mesher]
  OutputOptions output;             // [output]
  FlowOptions flow;                 // [flow]
  BoundaryOptions boundary;         // [boundary]
  SolverOptions solver;             // [solver]
  AdaptationOptions adaptation;     // [adaptation]

  // A section of the file (empty table if absent), for the modules that own it.
  const ParamTable& section(const std::string& section_name) const;
};

// Reads CASE_DIR/case.toml (or the given .toml file). Throws rebay::Error with file:line:column.
// `overrides` are "section.key=value" strings (value in TOML syntax: 3, 0.5, "roe", [1, 2]) that
// replace or add keys before validation, as from the command line's --set.
CaseConfig load_case(const std::filesystem::path& case_dir_or_file,
                     const std::vector<std::string>& overrides = {});

// Checks that the case can be solved: a [flow] section and a condition for every marker.
void require_flow_case(const CaseConfig& config);

// The geometry section alone, for tests and other front ends.
Domain build_domain(const ParamTable& geometry, const std::filesystem::path& base_dir);

// The sections and keys load_case() accepts, for `rebay check` listings and the docs test.
std::vector<std::string> known_sections();
// Every key of a section (for geometry: the keys of the section and of its curves), for the docs test.
std::vector<std::string> known_keys(const std::string& section);
std::vector<std::string> known_boundary_kinds();   // the [boundary] words
std::vector<std::string> known_sensors();          // adaptation.sensors
std::vector<std::string> known_solution_fields();  // output.fields

}  // namespace rebay
