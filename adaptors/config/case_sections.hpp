// The flow-side sections of case.toml ([flow], [boundary], [solver], [adaptation]) and the checks
// shared by every section builder. Internal to adaptors/config: load_case() calls these; the option
// structs they fill are declared in case_config.hpp and documented key by key in cases/README.md.
#pragma once

#include <limits>
#include <span>
#include <string>
#include <vector>

#include "config/case_config.hpp"
#include "core/params.hpp"

namespace rebay::config {

// The specs of each section (what validate() checks and the docs test lists).
const std::vector<ParamSpec>& flow_specs();
const std::vector<ParamSpec>& solver_specs();
const std::vector<ParamSpec>& adaptation_specs();

FlowOptions build_flow(const ParamTable& flow);
// `markers`: the boundary markers of the geometry; every one needs a condition and every condition
// a marker. An empty [boundary] with no markers known (3D) is accepted.
BoundaryOptions build_boundary(const ParamTable& boundary, const std::vector<std::string>& markers);
SolverOptions build_solver(const ParamTable& solver);
AdaptationOptions build_adaptation(const ParamTable& adaptation);

// Checks shared by the builders: each fails naming the key, the value and what is allowed.
double in_range(const ParamTable& t, const std::string& key, double value, double lo, double hi);
int int_in_range(const ParamTable& t, const std::string& key, std::int64_t value, std::int64_t lo,
                 std::int64_t hi);
const std::string& one_of(const ParamTable& t, const std::string& key, const std::string& value,
                          std::span<const std::string> allowed, const std::string& what);

// A copy of `t` in which a number under `key` becomes a one-element list (keys that take either).
ParamTable number_as_list(const ParamTable& t, const std::string& key);

inline constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace rebay::config
