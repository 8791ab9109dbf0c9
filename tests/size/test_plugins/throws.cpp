// A plug-in whose registration fails (here: it registers a name twice).
#include <rebay/plugin_api.hpp>

static rebay::SizeFieldPtr make(const rebay::ParamTable&, const rebay::SizeFieldContext&,
                                const rebay::SizeFieldRegistry&) {
  return std::make_shared<rebay::UniformSizeField>(1.0);
}

static void register_providers(rebay::SizeFieldRegistry& registry) {
  registry.add({"twice", "first", {}, make});
  registry.add({"twice", "second", {}, make});
}

REBAY_PLUGIN(register_providers)
