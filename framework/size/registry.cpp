#include "size/registry.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "size/composition.hpp"
#include "size/gradation.hpp"

namespace rebay {

namespace {

const std::vector<ParamSpec>& modifier_specs() {
  static const std::vector<ParamSpec> specs = {
      ParamSpec::optional_param("scale", ParamType::Double,
                                "multiplies the size everywhere (> 0; < 1 refines)"),
      ParamSpec::optional_param("hmin", ParamType::Double, "the size is at least hmin (>= 0)"),
      ParamSpec::optional_param("hmax", ParamType::Double, "the size is at most hmax (> 0)"),
      ParamSpec::optional_param(
          "gradation", ParamType::Double,
          "g in h(x) <= h(y) + g |x - y| (> 0; 0 = off); the [size] table defaults to 0.3"),
  };
  return specs;
}

std::string padded(std::string s, std::size_t width) {
  if (s.size() < width) s.resize(width, ' ');
  return s;
}

}  // namespace

std::span<const ParamSpec> size_modifier_params() { return modifier_specs(); }

void SizeFieldRegistry::add(SizeFieldProvider provider) {
  REBAY_CHECK(!provider.name.empty(), "a size-field provider needs a name");
  REBAY_CHECK(provider.factory, "the size-field provider '" << provider.name << "' has no factory");
  if (const SizeFieldProvider* existing = find(provider.name))
    REBAY_FAIL("the size-field provider '" << provider.name << "' from " << provider.origin
                                           << " is already registered (from " << existing->origin
                                           << ")");
  providers_.push_back(std::move(provider));
}

void SizeFieldRegistry::add_or_replace(SizeFieldProvider provider) {
  for (SizeFieldProvider& p : providers_) {
    if (p.name == provider.name) {
      REBAY_CHECK(provider.factory, "the size-field provider '" << provider.name << "' has no factory");
      p = std::move(provider);
      return;
    }
  }
  add(std::move(provider));
}

const SizeFieldProvider* SizeFieldRegistry::find(std::string_view name) const {
  for (const SizeFieldProvider& p : providers_)
    if (p.name == name) return &p;
  return nullptr;
}

SizeFieldPtr SizeFieldRegistry::create(const ParamTable& table,
                                       const SizeFieldContext& context) const {
  const std::string& type = table.get_string("type");
  const SizeFieldProvider* provider = find(type);
  if (!provider) {
    std::vector<std::string> names;
    for (const SizeFieldProvider& p : providers_) names.push_back(p.name);
    std::string message = "unknown size-field type \"" + type + "\"";
    const std::string suggestion = closest_match(type, names);
    if (!suggestion.empty()) message += "; did you mean \"" + suggestion + "\"?";
    message += " (known:";
    for (const std::string& n : names) message += " " + n;
    table.fail("type", message + ")");
  }
  std::vector<ParamSpec> specs = provider->params;
  specs.insert(specs.begin(), ParamSpec::required_param("type", ParamType::String, "provider"));
  for (const ParamSpec& m : modifier_specs())
    if (std::none_of(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.key == m.key; }))
      specs.push_back(m);
  table.validate(specs);
  const ParamTable full = table.with_defaults(specs);

  SizeFieldPtr field = provider->factory(full, context, *this);
  REBAY_CHECK(field, "the size-field provider '" << type << "' (" << provider->origin
                                                 << ") returned no field");
  // The provider's own values must be valid before any clamping hides them.
  if (const auto box = context.box()) check_size_field_on_box(*field, *box, table);
  return apply_size_modifiers(std::move(field), full, context);
}

SizeFieldPtr apply_size_modifiers(SizeFieldPtr field, const ParamTable& table,
                                  const SizeFieldContext& context) {
  if (table.contains("scale"))
    field = std::make_shared<ScaledSizeField>(std::move(field), table.get_positive("scale"));
  if (table.contains("hmin") || table.contains("hmax")) {
    double hmin = 0.0, hmax = std::numeric_limits<double>::infinity();
    if (table.contains("hmin")) {
      hmin = table.get_double("hmin");
      if (!(hmin >= 0.0) || !std::isfinite(hmin))
        table.fail("hmin", "must be a finite number >= 0, got " + to_string(table.find("hmin")->value));
    }
    if (table.contains("hmax")) hmax = table.get_positive("hmax");
    if (hmin > hmax)
      table.fail("hmin", "must not exceed hmax = " + to_string(ParamValue(hmax)) + ", got " +
                             to_string(ParamValue(hmin)));
    field = std::make_shared<ClampedSizeField>(std::move(field), hmin, hmax);
  }
  if (table.contains("gradation")) {
    const double g = table.get_double("gradation");
    if (!(g >= 0.0) || !std::isfinite(g))
      table.fail("gradation", "must be a finite number >= 0 (0 switches gradation off), got " +
                                  to_string(table.find("gradation")->value));
    if (g > 0.0 && field->lipschitz_bound() > g) {
      const auto box = context.box();
      if (!box)
        table.fail("gradation",
                   "gradation needs the domain's extent, and none is known here (no geometry)");
      field = std::make_shared<GradedSizeField>(std::move(field), g, *box);
    }
  }
  return field;
}

SizeFieldPtr create_size_field(const ParamTable& size_section, const SizeFieldContext& context,
                               const SizeFieldRegistry& registry) {
  if (size_section.contains("gradation")) return registry.create(size_section, context);
  ParamTable with_gradation = size_section;
  with_gradation.set("gradation", kDefaultGradation);
  return registry.create(with_gradation, context);
}

void check_size_field_on_box(const SizeField& field, const Box2& box, const ParamTable& where,
                             std::string_view key, int n) {
  n = std::max(n, 2);
  std::vector<Vec2> xs;
  xs.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  const Vec2 d = box.size() / static_cast<double>(n - 1);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      xs.push_back(box.lo + Vec2(d.x() * i, d.y() * j));
  std::vector<double> hs(xs.size());
  field.size_batch(xs, hs);
  for (std::size_t k = 0; k < xs.size(); ++k) {
    if (hs[k] > 0.0 && std::isfinite(hs[k])) continue;
    std::ostringstream message;
    message << "the size field '" << field.name() << "' is "
            << (std::isnan(hs[k]) ? std::string("NaN") : to_string(ParamValue(hs[k]))) << " at (" << xs[k].x()
            << ", " << xs[k].y()
            << ") in the domain's bounding box; a size must be positive and finite everywhere";
    if (key.empty()) where.fail_table(message.str());
    where.fail(key, message.str());
  }
}

std::string SizeFieldRegistry::describe() const {
  std::ostringstream out;
  auto list = [&](const std::vector<ParamSpec>& specs) {
    for (const ParamSpec& s : specs) {
      std::string what = to_string(s.type);
      std::string def = s.required ? "required"
                        : s.default_value ? "default " + to_string(*s.default_value)
                                          : "optional";
      out << "    " << padded(s.key, 12) << " " << padded(what, 16) << " " << padded(def, 18) << " "
          << s.help << "\n";
    }
  };
  for (const SizeFieldProvider& p : providers_) {
    out << p.name << " - " << p.summary;
    if (p.origin != "built-in") out << " [" << p.origin << "]";
    out << "\n";
    list(p.params);
  }
  out << "Every field also accepts:\n";
  list(modifier_specs());
  return out.str();
}

}  // namespace rebay
