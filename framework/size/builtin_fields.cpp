#include "size/builtin_fields.hpp"

#include "core/error.hpp"
#include "size/composition.hpp"
#include "size/distance.hpp"

namespace rebay {

namespace {

SizeFieldPtr make_uniform(const ParamTable& p, const SizeFieldContext&, const SizeFieldRegistry&) {
  return std::make_shared<UniformSizeField>(p.get_positive("h"));
}

SizeFieldPtr make_min(const ParamTable& p, const SizeFieldContext& context,
                      const SizeFieldRegistry& registry) {
  const std::vector<ParamTablePtr>& tables = p.get_tables("fields");
  if (tables.empty()) p.fail("fields", "needs at least one field table");
  std::vector<SizeFieldPtr> parts;
  for (std::size_t i = 0; i < tables.size(); ++i) {
    ParamTable part = *tables[i];
    if (part.path().empty()) part.set_path(p.qualified("fields") + "[" + std::to_string(i) + "]");
    parts.push_back(registry.create(part, context));
  }
  if (parts.size() == 1) return parts[0];
  return std::make_shared<MinSizeField>(std::move(parts));
}

SizeFieldPtr make_distance(const ParamTable& p, const SizeFieldContext& context,
                           const SizeFieldRegistry&) {
  if (context.boundaries.empty())
    p.fail_table("a distance field needs the case's boundary curves, and there are none here");
  DistanceSizeLaw law;
  law.h0 = p.get_positive("h0");
  law.growth = p.get_positive("growth");
  if (p.contains("hmax")) law.hmax = p.get_positive("hmax");
  law.dmin = p.get_double("dmin");
  if (law.hmax < law.h0) p.fail("hmax", "must be >= h0 = " + to_string(ParamValue(law.h0)));
  if (!(law.dmin >= 0.0)) p.fail("dmin", "must be >= 0");
  std::vector<std::string> markers;
  if (p.contains("boundaries")) markers = p.get_strings("boundaries");
  std::vector<std::pair<Vec2, Vec2>> segments;
  try {
    segments = segments_of(context.boundaries, markers);
  } catch (const Error& e) {
    p.fail("boundaries", e.what());
  }
  if (segments.empty()) p.fail("boundaries", "the chosen curves have no segments");
  return std::make_shared<DistanceSizeField>(std::move(segments), law);
}

}  // namespace

void register_framework_size_fields(SizeFieldRegistry& registry) {
  registry.add({"uniform", "a constant size h",
                {ParamSpec::required_param("h", ParamType::Double, "the target edge length (> 0)")},
                make_uniform});
  registry.add({"min", "the pointwise minimum of several fields",
                {ParamSpec::required_param("fields", ParamType::TableList,
                                           "the fields, each a table with its own type")},
                make_min});
  registry.add(
      {"distance",
       "h = min(hmax, h0 + growth * max(0, d - dmin)), d the distance to boundary curves "
       "(Gmsh Distance + Threshold)",
       {ParamSpec::optional_param("boundaries", ParamType::StringList,
                                  "markers of the curves to measure from (default: all)"),
        ParamSpec::required_param("h0", ParamType::Double, "the size on the curves (> 0)"),
        ParamSpec::with_default("growth", 0.3, "the size's growth per unit distance (> 0)"),
        ParamSpec::optional_param("hmax", ParamType::Double, "the largest size (default: none)"),
        ParamSpec::with_default("dmin", 0.0, "h = h0 up to this distance (>= 0)")},
       make_distance});
}

}  // namespace rebay
