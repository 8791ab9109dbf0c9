// Case validation of the flow-side sections ([flow], [boundary], [solver], [adaptation], [output]):
// unknown keys with a suggestion, wrong types, out-of-range values and missing files, each naming the
// file, the line and the key; --set overrides; the defaults agree with the solver's; every key is
// documented in cases/README.md.
#include <gtest/gtest.h>

#include "adapt_test_util.hpp"
#include "config/case_config.hpp"
#include "euler2d/euler_options.hpp"
#include "pipeline/mesh_case.hpp"
#include "adapt/estimator_fields.hpp"
#include "adapt/local_adapt.hpp"

namespace rebay {
namespace {

using adapt_test::error_of;
using adapt_test::flow_case_text;
using adapt_test::write_case;

std::string load_error(const std::string& name, const std::string& text, const std::vector<std::string>& set = {}) {
  const auto dir = write_case(name, text);
  return error_of([&] { load_case(dir, set); });
}

// The line (1-based) of the first occurrence of `needle` in `text`.
int line_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

TEST(CaseSections, AValidFlowCaseLoadsWithTypedOptions) {
  const auto dir = write_case("valid", flow_case_text(R"(
[solver]
flux = "hllc"
cfl = 10
iterations = 300

[adaptation]
cycles = 3
complexity = 2000
sensors = ["mach", "entropy"]
hmin = 0.01
)"));
  const CaseConfig c = load_case(dir);
  EXPECT_TRUE(c.flow.present);
  EXPECT_EQ(c.flow.mach, 0.5);
  ASSERT_EQ(c.boundary.conditions.size(), 2u);
  for (const BoundaryConditionOption& b : c.boundary.conditions) {
    EXPECT_EQ(b.kind, b.marker == "body" ? "slip_wall" : "far_field");
    EXPECT_EQ(b.monitor, b.marker == "body");  // walls count in the forces by default
  }
  EXPECT_EQ(c.solver.flux, "hllc");
  EXPECT_EQ(c.solver.cfl, 10.0);
  EXPECT_EQ(c.solver.iterations, 300);
  EXPECT_EQ(c.adaptation.cycles, 3);
  ASSERT_EQ(c.adaptation.complexity.size(), 1u);  // a number becomes a one-element list
  EXPECT_EQ(c.adaptation.complexity[0], 2000.0);
  EXPECT_EQ(c.adaptation.sensors.size(), 2u);
  EXPECT_EQ(c.adaptation.hmin, 0.01);
}

TEST(CaseSections, UnknownKeySuggestsTheClosestAndNamesFileLineKey) {
  const std::string text = flow_case_text("\n[solver]\ncfll = 4\n");
  const std::string e = load_error("unknown", text);
  EXPECT_NE(e.find("case.toml:" + std::to_string(line_of(text, "cfll")) + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("solver.cfll: unknown key; did you mean 'cfl'?"), std::string::npos) << e;
  const std::string a = load_error("unknown_a", flow_case_text("\n[adaptation]\ncomplexity = 100\ncyles = 2\n"));
  EXPECT_NE(a.find("adaptation.cyles: unknown key; did you mean 'cycles'?"), std::string::npos) << a;
  const std::string s = load_error("unknown_s", R"([case]
name = "x"
[[geometry.boundary]]
type = "circle"
center = [0.0, 0.0]
radius = 1.0
marker = "farfield"
[size]
type = "uniform"
h = 0.1
[flow]
mach = 0.5
mahc = 0.3
)");
  EXPECT_NE(s.find("flow.mahc: unknown key; did you mean 'mach'?"), std::string::npos) << s;
}

TEST(CaseSections, WrongTypeNamesTheExpectedType) {
  const std::string text = flow_case_text("\n[solver]\niterations = \"many\"\n");
  const std::string e = load_error("type", text);
  EXPECT_NE(e.find(":" + std::to_string(line_of(text, "\"many\"")) + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("solver.iterations: must be a integer"), std::string::npos) << e;
  const std::string b = load_error("type_b", flow_case_text("\n[adaptation]\ncomplexity = 100\nregenerate = 1\n"));
  EXPECT_NE(b.find("adaptation.regenerate: must be a boolean"), std::string::npos) << b;
}

TEST(CaseSections, OutOfRangeValuesNameTheRange) {
  std::string text = flow_case_text();
  text.replace(text.find("mach = 0.5"), 10, "mach = -2.0");
  const std::string e = load_error("range", text);
  EXPECT_NE(e.find("case.toml:" + std::to_string(line_of(text, "mach = -2")) + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("flow.mach: must be in [0.001, 50], got -2"), std::string::npos) << e;
  const std::string o = load_error("range_o", flow_case_text("\n[solver]\norder = 3\n"));
  EXPECT_NE(o.find("solver.order: must be 1 or 2, got 3"), std::string::npos) << o;
  const std::string p = load_error("range_p", flow_case_text("\n[adaptation]\ncomplexity = 100\np = 0.5\n"));
  EXPECT_NE(p.find("adaptation.p: must be in [1, 16], got 0.5"), std::string::npos) << p;
  const std::string w = load_error("range_w", flow_case_text("\n[solver]\nflux = \"roee\"\n"));
  EXPECT_NE(w.find("solver.flux: unknown flux 'roee'; did you mean 'roe'?"), std::string::npos) << w;
  const std::string n = load_error("range_n", flow_case_text("\n[adaptation]\ncycles = 2\n"));
  EXPECT_NE(n.find("adaptation.complexity"), std::string::npos) << n;  // the estimator needs a target
  const std::string f = load_error("range_f", flow_case_text("\n[adaptation]\ncomplexity = 100\nsplit_factor = 1.5\n"));
  EXPECT_NE(f.find("adaptation.split_factor: must be in [1, 1.15], got 1.5"), std::string::npos) << f;
  const std::string t = load_error("range_t", flow_case_text("\n[solver]\ntime = \"ssp_rk3\"\n"));
  EXPECT_NE(t.find("solver.time: the unsteady scheme ssp_rk3 needs solver.end_time > 0"), std::string::npos) << t;
}

TEST(CaseSections, BoundaryMarkersAreCheckedBothWays) {
  std::string text = flow_case_text();
  text.replace(text.find("body = \"slip_wall\""), 18, "bdy = \"slip_wall\"");
  const std::string e = load_error("marker", text);
  EXPECT_NE(e.find("boundary.bdy: no boundary of the geometry has the marker 'bdy'; did you mean 'body'?"),
            std::string::npos)
      << e;
  std::string missing = flow_case_text();
  missing.replace(missing.find("body = \"slip_wall\""), 18, "");
  const std::string m = load_error("marker_missing", missing);
  EXPECT_NE(m.find("the marker 'body' has no boundary condition"), std::string::npos) << m;
  std::string kind = flow_case_text();
  kind.replace(kind.find("\"slip_wall\""), 11, "\"slipwall\"");
  const std::string k = load_error("marker_kind", kind);
  EXPECT_NE(k.find("boundary.body: unknown boundary condition 'slipwall'; did you mean 'slip_wall'?"),
            std::string::npos)
      << k;
  std::string table = flow_case_text();
  table.replace(table.find("\"slip_wall\""), 11, "{ type = \"far_field\", monitor = true }");
  const std::string t = load_error("marker_table", table);
  EXPECT_NE(t.find("boundary.body.monitor: only a slip wall carries forces"), std::string::npos) << t;
}

TEST(CaseSections, MissingFileNamesTheKeyAndThePathTried) {
  const std::string text = R"([[geometry.boundary]]
type = "selig"
file = "no_such_airfoil.dat"
[size]
type = "uniform"
h = 0.1
)";
  const std::string e = load_error("missing", text);
  EXPECT_NE(e.find("case.toml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("geometry.boundary[1].file: the file 'no_such_airfoil.dat' does not exist (tried /"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("no_such_airfoil.dat"), std::string::npos) << e;
}

TEST(CaseSections, SetOverridesReplaceKeysBeforeValidation) {
  const auto dir = write_case("set", flow_case_text("\n[adaptation]\ncomplexity = [100, 200]\n"));
  const CaseConfig c = load_case(dir, {"adaptation.cycles=7", "solver.flux=\"rusanov\"", "adaptation.complexity=50"});
  EXPECT_EQ(c.adaptation.cycles, 7);
  EXPECT_EQ(c.solver.flux, "rusanov");
  EXPECT_EQ(c.adaptation.complexity, std::vector<double>{50.0});
  const std::string e = error_of([&] { load_case(dir, {"solver.cfl=-1"}); });
  EXPECT_NE(e.find("--set solver.cfl=-1: solver.cfl: must be in"), std::string::npos) << e;
  const std::string s = error_of([&] { load_case(dir, {"solvr.cfl=1"}); });
  EXPECT_NE(s.find("unknown section 'solvr'; did you mean 'solver'?"), std::string::npos) << s;
  const std::string f = error_of([&] { load_case(dir, {"cfl=1"}); });
  EXPECT_NE(f.find("expected SECTION.KEY=VALUE"), std::string::npos) << f;
}

TEST(CaseSections, SolverDefaultsAreTheEulerSolversDefaults) {
  const SolverOptions s;
  const euler2d::EulerOptions e;
  EXPECT_EQ(euler2d::flux_scheme_from_name(s.flux), e.flux);
  EXPECT_EQ(s.order, e.order);
  EXPECT_EQ(euler2d::limiter_from_name(s.limiter), e.limiter);
  EXPECT_EQ(s.limiter_k, e.limiter_k);
  EXPECT_EQ(s.entropy_fix, e.entropy_fix);
  EXPECT_EQ(euler2d::time_scheme_from_name(s.time), e.time);
  EXPECT_EQ(s.cfl, e.cfl_start);
  EXPECT_EQ(s.cfl_max, e.cfl_max);
  EXPECT_EQ(s.cfl_ramp, e.cfl_ramp);
  EXPECT_EQ(s.cfl_min, e.cfl_min);
  EXPECT_EQ(s.rk_stages, e.rk_stages);
  EXPECT_EQ(s.iterations, e.max_iterations);
  EXPECT_EQ(s.tolerance, e.tolerance_orders);
  EXPECT_EQ(s.absolute_tolerance, e.absolute_tolerance);
  EXPECT_EQ(s.end_time, e.end_time);
  EXPECT_EQ(s.max_relative_update, e.max_relative_update);
  EXPECT_EQ(s.linear_iterations, e.linear_max_iterations);
  EXPECT_EQ(s.linear_tolerance, e.linear_tolerance);
  EXPECT_EQ(s.freeze_limiter_orders, e.freeze_limiter_orders);
  EXPECT_EQ(s.freeze_limiter_stall, e.freeze_limiter_stall);
  EXPECT_EQ(s.divergence_orders, e.divergence_orders);
  EXPECT_EQ(s.threads, e.threads);
  EXPECT_EQ(FlowOptions{}.gamma, e.gamma);
  // Every accepted boundary word is one the solver knows.
  for (const std::string& kind : known_boundary_kinds()) EXPECT_NO_THROW(euler2d::bc_kind_from_name(kind)) << kind;
}

// The [adaptation] keys of local re-insertion default to adapt_mesh's own defaults, and `rebay run`
// passes them on to adapt_mesh (app/adaptive_run.cpp).
TEST(CaseSections, AdaptationDefaultsAreAdaptMeshsDefaults) {
  EXPECT_EQ(AdaptationOptions{}.coarsen_factor, AdaptOptions{}.coarsen_factor);
  EXPECT_EQ(AdaptationOptions{}.split_factor, AdaptOptions{}.split_factor);
}

// cases/README.md documents every key: each appears as `key` in its section's part of the file.
TEST(CaseSections, EveryKeyIsDocumentedInCasesReadme) {
  const std::string readme = adapt_test::read_text(std::filesystem::path(REBAY_SOURCE_DIR) / "cases/README.md");
  ASSERT_FALSE(readme.empty());
  auto section_text = [&](const std::string& section) {
    const std::size_t at = readme.find("\n## [" + section + "]");
    if (at == std::string::npos) return std::string();
    const std::size_t end = readme.find("\n## ", at + 4);
    return readme.substr(at, end == std::string::npos ? std::string::npos : end - at);
  };
  for (const std::string& section : known_sections()) {
    const std::string part = section_text(section);
    EXPECT_FALSE(part.empty()) << "cases/README.md has no '## [" << section << "]' part";
    for (const std::string& key : known_keys(section))
      EXPECT_NE(part.find("`" + key + "`"), std::string::npos) << "[" << section << "] " << key << " undocumented";
  }
  // The size providers' keys (built-in and estimators) and the modifiers.
  SizeFieldRegistry registry = make_registry();
  register_estimators(registry, nullptr);
  const std::string size = section_text("size");
  for (const SizeFieldProvider& p : registry.providers()) {
    EXPECT_NE(size.find("`" + p.name + "`"), std::string::npos) << "size provider " << p.name << " undocumented";
    for (const ParamSpec& s : p.params)
      EXPECT_NE(size.find("`" + s.key + "`"), std::string::npos) << p.name << "." << s.key << " undocumented";
  }
  for (const ParamSpec& s : size_modifier_params())
    EXPECT_NE(size.find("`" + s.key + "`"), std::string::npos) << s.key << " undocumented";
  for (const std::string& w : known_boundary_kinds()) EXPECT_NE(readme.find("`" + w + "`"), std::string::npos) << w;
  for (const std::string& w : known_sensors()) EXPECT_NE(readme.find("`" + w + "`"), std::string::npos) << w;
}

}  // namespace
}  // namespace rebay
