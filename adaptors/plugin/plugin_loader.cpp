#include "plugin/plugin_loader.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>

#include "core/error.hpp"
#include "plugin/include/rebay/plugin_api.hpp"

namespace rebay {

namespace {

[[noreturn]] void plugin_fail(const ParamTable* where, std::string_view key, const std::string& message) {
  if (where) {
    if (key.empty()) where->fail_table(message);
    where->fail(key, message);
  }
  throw Error(message);
}

}  // namespace

std::vector<std::string> load_size_field_plugin(SizeFieldRegistry& registry,
                                                const std::filesystem::path& file,
                                                const ParamTable* where, std::string_view key) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    plugin_fail(where, key, "the plug-in '" + name + "' does not exist (tried " +
                                std::filesystem::absolute(file, ec).string() + ")");
  // dlopen searches the library path for a bare name; a path with a slash is taken as it is.
  const std::string open_name = file.has_parent_path() ? name : "./" + name;
  void* handle = dlopen(open_name.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    plugin_fail(where, key, "the plug-in '" + name + "' is not a loadable shared library (" +
                                (why ? why : "dlopen failed") + ")");
  }
  // The handle is never closed: the providers' code and the fields they make live in the library.
  dlerror();
  void* symbol = dlsym(handle, REBAY_PLUGIN_ENTRY_NAME);
  if (!symbol)
    plugin_fail(where, key, "the plug-in '" + name + "' has no entry point '" +
                                REBAY_PLUGIN_ENTRY_NAME +
                                "'; a plug-in defines it with REBAY_PLUGIN(...) from "
                                "rebay/plugin_api.hpp");
  const auto entry = reinterpret_cast<plugin::EntryPoint>(symbol);

  SizeFieldRegistry local;
  std::uint32_t plugin_abi = 0, plugin_layout = 0;
  char message[1024] = {0};
  const int status = entry(REBAY_PLUGIN_ABI_VERSION, plugin::layout_fingerprint(), &plugin_abi,
                           &plugin_layout, &local, message, sizeof message);
  if (status == plugin::kAbiMismatch) {
    if (plugin_abi != REBAY_PLUGIN_ABI_VERSION)
      plugin_fail(where, key, "the plug-in '" + name + "' was built for plug-in ABI " +
                                  std::to_string(plugin_abi) + ", but this rebay has ABI " +
                                  std::to_string(REBAY_PLUGIN_ABI_VERSION) +
                                  "; rebuild it against this rebay's installed package");
    plugin_fail(where, key, "the plug-in '" + name +
                                "' was built with different C++ type layouts (another compiler, "
                                "standard library or rebay build); rebuild it against this "
                                "rebay's installed package");
  }
  if (status != plugin::kRegistered)
    plugin_fail(where, key, "the plug-in '" + name + "' failed to register its providers" +
                                (message[0] ? std::string(": ") + message : std::string()));
  std::vector<std::string> names;
  for (SizeFieldProvider provider : local.providers()) {
    provider.origin = name;
    names.push_back(provider.name);
    try {
      registry.add(std::move(provider));
    } catch (const Error& e) {
      plugin_fail(where, key, e.what());
    }
  }
  if (names.empty())
    plugin_fail(where, key, "the plug-in '" + name + "' registered no provider");
  return names;
}

std::vector<std::filesystem::path> plugin_search_path(const std::filesystem::path& file,
                                                      const SizeFieldContext& context) {
  std::vector<std::filesystem::path> tried{context.resolve(file)};
  if (file.has_parent_path()) return tried;  // a path is taken as given
  if (const char* env = std::getenv("REBAY_PLUGIN_PATH")) {
    std::string_view list(env);
    while (!list.empty()) {
      const std::size_t colon = list.find(':');
      const std::string_view dir = list.substr(0, colon);
      if (!dir.empty()) tried.push_back(std::filesystem::path(dir) / file);
      list = colon == std::string_view::npos ? std::string_view() : list.substr(colon + 1);
    }
  }
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) tried.push_back(exe.parent_path() / "plugins" / file);
  return tried;
}

namespace {

SizeFieldPtr make_plugin_field(const ParamTable& p, const SizeFieldContext& context,
                               const SizeFieldRegistry&) {
  SizeFieldRegistry local;
  const std::vector<std::filesystem::path> candidates = plugin_search_path(p.get_string("file"), context);
  std::filesystem::path library = candidates.front();
  for (const std::filesystem::path& candidate : candidates)
    if (std::filesystem::exists(candidate)) {
      library = candidate;
      break;
    }
  if (!std::filesystem::exists(library) && candidates.size() > 1) {
    std::string list;
    for (const std::filesystem::path& c : candidates) list += (list.empty() ? "" : ", ") + c.string();
    p.fail("file", "cannot find the plug-in '" + p.get_string("file") + "' (tried " + list +
                       "); give its path relative to the case directory or add its folder to REBAY_PLUGIN_PATH");
  }
  const std::vector<std::string> names = load_size_field_plugin(local, library, &p, "file");
  std::string chosen;
  if (p.contains("provider")) {
    chosen = p.get_string("provider");
    if (std::find(names.begin(), names.end(), chosen) == names.end()) {
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "'" : ", '") + n + "'";
      p.fail("provider", "the plug-in '" + p.get_string("file") + "' has no provider '" + chosen +
                             "' (it registers " + list + ")");
    }
  } else {
    if (names.size() != 1) {
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "'" : ", '") + n + "'";
      p.fail("file", "the plug-in registers several providers (" + list +
                         "); choose one with the key 'provider'");
    }
    chosen = names[0];
  }
  ParamTable params(p.qualified("params"), p.location_of("params"));
  if (p.contains("params")) {
    params = p.get_table("params");
    if (params.path().empty()) params.set_path(p.qualified("params"));
  }
  if (params.contains("type")) params.fail("type", "is set by the key 'provider' of the plugin table");
  params.set("type", chosen, p.location_of(p.contains("provider") ? "provider" : "file"));
  return local.create(params, context);
}

}  // namespace

void register_plugin_size_field(SizeFieldRegistry& registry) {
  registry.add({"plugin", "a provider from a plug-in (a shared library built against rebay)",
                {ParamSpec::required_param("file", ParamType::String,
                                           "the plug-in library (relative to the case directory)"),
                 ParamSpec::optional_param("provider", ParamType::String,
                                           "which of its providers (needed if it has several)"),
                 ParamSpec::optional_param("params", ParamType::Table,
                                           "the chosen provider's own keys")},
                make_plugin_field});
}

}  // namespace rebay
