// SizeFieldRegistry: size-field providers created by name from the case file.
//
// A provider registers a factory and a self-description of its parameters (types, defaults, help
// text), so that `rebay fields` can list every provider and the case checker can reject an unknown
// key before any work. The registry is an object passed in (no global singleton): the app fills one
// with the built-in providers (register_builtin_size_fields in adaptors/size/), plug-ins add theirs,
// and the adaptive loop may add a solution-error estimator whose factory captures the current
// solution.
//
// A field's table in the case file:
//   type = "<provider>"               which provider
//   <the provider's own keys>
//   scale, hmin, hmax, gradation      the common modifiers, applied in this order to any field
//                                     (size_modifier_params() describes them)
// The top-level [size] table goes through create_size_field(), which applies gradation g = 0.3
// unless the table says otherwise (`gradation = 0` switches it off).
#pragma once

#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/params.hpp"
#include "size/size_context.hpp"
#include "size/size_field.hpp"

namespace rebay {

class SizeFieldRegistry;

// Creates a field from its (validated, default-completed) parameters. Throws rebay::Error naming the
// key (ParamTable::fail) for bad input. `registry` lets composite providers create their parts.
using SizeFieldFactory = std::function<SizeFieldPtr(
    const ParamTable& params, const SizeFieldContext& context, const SizeFieldRegistry& registry)>;

struct SizeFieldProvider {
  std::string name;                // the case file's `type`
  std::string summary;             // one line for `rebay fields`
  std::vector<ParamSpec> params;   // the provider's own keys (not `type`, not the modifiers)
  SizeFieldFactory factory;
  std::string origin = "built-in"; // or the plug-in file that registered it
};

inline constexpr double kDefaultGradation = 0.3;

class SizeFieldRegistry {
 public:
  // Adds a provider; a name already present is an Error naming both origins.
  void add(SizeFieldProvider provider);
  // Adds or replaces (for example an estimator re-registered each adaptive cycle).
  void add_or_replace(SizeFieldProvider provider);

  const SizeFieldProvider* find(std::string_view name) const;
  const std::vector<SizeFieldProvider>& providers() const { return providers_; }

  // Creates the field that `table` describes: checks `type` and every key (unknown keys suggest
  // the closest known one), fills defaults, calls the factory, applies the modifiers present and,
  // if the context knows the domain box, samples the field there: a non-positive, infinite or NaN
  // size is an Error naming the table and the place.
  SizeFieldPtr create(const ParamTable& table, const SizeFieldContext& context) const;

  // The listing printed by `rebay fields`: every provider, its parameters and the common keys.
  std::string describe() const;

 private:
  std::vector<SizeFieldProvider> providers_;  // in registration order
};

// The keys every field table accepts besides its provider's: scale, hmin, hmax, gradation.
std::span<const ParamSpec> size_modifier_params();

// Applies the modifiers present in `table` to `field`: h -> scale h, then clamp to [hmin, hmax],
// then gradation (needs the context's box). Exposed for code that builds fields directly
// (estimators), which should get the same treatment.
SizeFieldPtr apply_size_modifiers(SizeFieldPtr field, const ParamTable& table,
                                  const SizeFieldContext& context);

// The case file's [size] section: like registry.create(), with gradation g = kDefaultGradation
// unless the section sets `gradation` (0 switches it off).
SizeFieldPtr create_size_field(const ParamTable& size_section, const SizeFieldContext& context,
                               const SizeFieldRegistry& registry);

// Samples `field` on an n x n grid over `box` (and its corners); the first non-positive, infinite or
// NaN value is an Error "<where>: the size field <name> is <v> at (x, y); ...". `where` is the
// table whose key is blamed, `key` the key ("" for the table as a whole).
void check_size_field_on_box(const SizeField& field, const Box2& box, const ParamTable& where,
                             std::string_view key = "", int n = 33);

}  // namespace rebay
