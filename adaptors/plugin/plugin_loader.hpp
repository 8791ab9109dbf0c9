// Loading size-field plug-ins (adaptors/plugin/include/rebay/plugin_api.hpp describes the plug-in
// side): dlopen, look up the one entry point, check the ABI, register the providers.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/params.hpp"
#include "size/registry.hpp"

namespace rebay {

// Loads `file` and adds its providers to `registry` (their origin is the file); returns their names.
// Each failure is a rebay::Error naming the file and, if `where` is given, the case key `key` in
// that table: a missing file, a file that is not a shared library, no entry point
// `rebay_plugin_register`, a plug-in built for another ABI, a registration that throws, or a
// provider name that is already registered.
std::vector<std::string> load_size_field_plugin(SizeFieldRegistry& registry,
                                                const std::filesystem::path& file,
                                                const ParamTable* where = nullptr,
                                                std::string_view key = "");

// Where the `plugin` provider looks for `file`: relative to the case directory; and, for a bare
// file name (no folder), also in each folder of the environment variable REBAY_PLUGIN_PATH
// (colon-separated) and in the `plugins` folder next to the rebay program (build/plugins holds the
// example plug-in). The first that exists is loaded.
std::vector<std::filesystem::path> plugin_search_path(const std::filesystem::path& file,
                                                      const SizeFieldContext& context);

// The `plugin` provider: type = "plugin", file = "<library>", provider = "<name>" (optional when
// the library registers exactly one), params = { <that provider's keys> }.
void register_plugin_size_field(SizeFieldRegistry& registry);

}  // namespace rebay
