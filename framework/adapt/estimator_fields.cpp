#include "adapt/estimator_fields.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "core/error.hpp"

namespace rebay {

namespace {
std::uint64_t position_hash(const Vec2& p) {
  return std::bit_cast<std::uint64_t>(p.x()) * 0x9E3779B97F4A7C15ull ^ std::bit_cast<std::uint64_t>(p.y());
}
}  // namespace

NodalSizeField::NodalSizeField(Mesh2 mesh, std::vector<double> h, std::string name)
    : mesh_(std::move(mesh)), h_(std::move(h)), name_(std::move(name)) {
  REBAY_CHECK(h_.size() == mesh_.points.size(),
              "nodal size field: " << h_.size() << " sizes for " << mesh_.points.size() << " points");
  locator_ = std::make_unique<PointLocator>(mesh_);
  node_of_.reserve(mesh_.points.size());
  for (Index i = 0; i < mesh_.num_points(); ++i) node_of_.emplace(position_hash(mesh_.points[i]), i);
  for (Index t = 0; t < mesh_.num_triangles(); ++t) {
    const Index a = mesh_.tri2vert[3 * t], b = mesh_.tri2vert[3 * t + 1], c = mesh_.tri2vert[3 * t + 2];
    const Vec2 e1 = mesh_.points[b] - mesh_.points[a], e2 = mesh_.points[c] - mesh_.points[a];
    const double det = e1.x() * e2.y() - e1.y() * e2.x();
    if (!(std::fabs(det) > 0.0)) continue;
    const double d1 = h_[b] - h_[a], d2 = h_[c] - h_[a];
    // grad h solves [e1 e2]^T g = (d1, d2).
    const Vec2 g((d1 * e2.y() - d2 * e1.y()) / det, (e1.x() * d2 - e2.x() * d1) / det);
    lipschitz_ = std::max(lipschitz_, g.norm());
  }
}

double NodalSizeField::size(const Vec2& x) const {
  const auto it = node_of_.find(position_hash(x));
  if (it != node_of_.end() && mesh_.points[it->second] == x) return h_[it->second];
  return locator_->interpolate(locator_->locate(x), h_);
}

namespace {

using S = ParamSpec;
using T = ParamType;

std::vector<SensorField> sensors_of(const ParamTable& p, const SolutionSnapshot& snapshot) {
  std::vector<std::string> names{"mach"};
  if (p.contains("sensors")) names = p.get_strings("sensors");
  if (names.empty()) p.fail("sensors", "needs at least one sensor");
  std::vector<std::string> known;
  for (const auto& [name, values] : snapshot.sensors) known.push_back(name);
  std::vector<SensorField> out;
  for (const std::string& name : names) {
    const auto it = snapshot.sensors.find(name);
    if (it == snapshot.sensors.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      const std::string near = closest_match(name, known);
      p.fail("sensors", "unknown sensor '" + name + "'" + (near.empty() ? "" : "; did you mean '" + near + "'?") +
                            " (known: " + list + ")");
    }
    const auto scale = snapshot.scales.find(name);
    out.push_back({name, it->second, scale == snapshot.scales.end() ? 1.0 : scale->second});
  }
  return out;
}

EstimateOptions options_of(const ParamTable& p) {
  EstimateOptions o;
  if (p.contains("complexity")) o.complexity = p.get_positive("complexity");
  if (p.contains("tolerance")) o.tolerance = p.get_positive("tolerance");
  if (p.contains("p")) o.p = p.get_double("p");
  if (p.contains("hmin")) o.hmin = p.get_double("hmin");
  if (p.contains("hmax")) o.hmax = p.get_positive("hmax");
  if (p.contains("gradation")) o.gradation = p.get_double("gradation");
  if (p.contains("epsilon")) o.epsilon = p.get_double("epsilon");
  if (p.contains("refine_limit")) o.refine_limit = p.get_double("refine_limit");
  if (p.contains("max_points")) o.max_points = p.get_positive("max_points");
  if (!(o.p >= 1.0 && o.p <= 16.0)) p.fail("p", "must be in [1, 16]");
  if (!(o.epsilon >= 0.0)) p.fail("epsilon", "must be >= 0");
  if (!(o.refine_limit >= 1.0)) p.fail("refine_limit", "must be >= 1");
  return o;
}

SizeFieldFactory factory(const std::string& name, std::shared_ptr<const SolutionSnapshot> snapshot,
                         std::shared_ptr<EstimateRecord> record) {
  return [name, snapshot, record](const ParamTable& p, const SizeFieldContext&,
                                  const SizeFieldRegistry&) -> SizeFieldPtr {
    if (!snapshot)
      p.fail("type", "the estimator '" + name +
                         "' needs a flow solution: name it in [adaptation] estimator (used by `rebay run`), "
                         "not as a size field of the first mesh");
    const std::vector<SensorField> sensors = sensors_of(p, *snapshot);
    EstimateOptions options = options_of(p);
    options.upper_bound = snapshot->upper_bound;
    if (name == "hessian" && options.complexity <= 0.0 && options.tolerance <= 0.0)
      p.fail_table("the hessian estimator needs complexity (a vertex count) or tolerance");
    if (name == "loehner" && options.complexity <= 0.0)
      p.fail_table("the loehner estimator needs complexity (a vertex count)");
    SizeEstimate estimate;
    try {
      estimate = name == "hessian" ? hessian_sizes(snapshot->mesh, sensors, options)
                                   : loehner_sizes(snapshot->mesh, sensors, options);
    } catch (const Error& e) {
      p.fail_table(e.what());
    }
    auto field = std::make_shared<NodalSizeField>(snapshot->mesh, estimate.h, name);
    if (record) {
      record->estimator = name;
      record->estimate = std::move(estimate);
    }
    return field;
  };
}

}  // namespace

void register_estimators(SizeFieldRegistry& registry, std::shared_ptr<const SolutionSnapshot> snapshot,
                         std::shared_ptr<EstimateRecord> record) {
  const ParamSpec sensors = S::optional_param("sensors", T::StringList,
                                              "solution variables: mach, density, pressure, entropy, velocity, "
                                              "total_enthalpy (default [\"mach\"])");
  const ParamSpec complexity = S::optional_param("complexity", T::Double, "target vertex count N");
  const ParamSpec max_points = S::with_default("max_points", 2e6, "refuse a tolerance asking for more vertices");
  registry.add_or_replace(
      {"hessian",
       "interpolation-error estimate from recovered Hessians of the flow solution, L^p-optimal isotropic "
       "sizes h = C lambda^(-p/(2p+2)) normalised to N vertices (adaptive loop only)",
       {sensors, complexity,
        S::optional_param("tolerance", T::Double, "or: target L^p interpolation error (sets N)"),
        S::with_default("p", 1.0, "the norm, in [1, 16]"), max_points},
       factory("hessian", snapshot, record)});
  registry.add_or_replace(
      {"loehner",
       "Loehner's normalised second-difference indicator of the flow solution, sizes equidistributing it, "
       "normalised to N vertices (adaptive loop only)",
       {sensors, complexity, S::with_default("epsilon", 0.05, "noise filter of the indicator (>= 0)"),
        S::with_default("refine_limit", 4.0, "h changes at most by this factor per cycle (>= 1)")},
       factory("loehner", snapshot, record)});
}

}  // namespace rebay
