// rebay/plugin_api.hpp: the one header a rebay plug-in includes.
//
// A plug-in is a shared library that adds size-field providers (a solution-error estimator, a
// company's own sizing rule) to rebay without rebuilding it. It defines one registration function
// and exports it with REBAY_PLUGIN:
//
//   #include <rebay/plugin_api.hpp>
//
//   class MyField final : public rebay::SizeField { ... };          // const and thread-safe
//
//   static void register_providers(rebay::SizeFieldRegistry& registry) {
//     registry.add({"my_field", "what it does",
//                   {rebay::ParamSpec::required_param("h", rebay::ParamType::Double, "help")},
//                   [](const rebay::ParamTable& p, const rebay::SizeFieldContext&,
//                      const rebay::SizeFieldRegistry&) -> rebay::SizeFieldPtr {
//                     return std::make_shared<MyField>(p.get_positive("h"));
//                   }});
//   }
//   REBAY_PLUGIN(register_providers)
//
// Build it against the installed package:
//   find_package(rebay REQUIRED)
//   add_library(my_plugin MODULE my_plugin.cpp)
//   target_link_libraries(my_plugin PRIVATE rebay::plugin_api)
// and name it in the case file:  [size]  type = "plugin"  file = "libmy_plugin.so"
//                                        provider = "my_field"  params = { h = 0.1 }
//
// ABI. REBAY_PLUGIN exports exactly one C function, `rebay_plugin_register`, whose signature uses C
// types only and never changes. rebay calls it with its ABI version and a layout fingerprint of the
// C++ types shared across the boundary; the plug-in reports its own and registers only if both
// match, so a plug-in built against another rebay (or another C++ standard library ABI) is refused
// with a clear message instead of crashing. A loaded plug-in stays loaded for the process's life.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <functional>
#include <memory>
#include <string>

#include "core/params.hpp"
#include "size/registry.hpp"
#include "size/size_field.hpp"

// Bump when SizeField, ParamTable, SizeFieldRegistry, SizeFieldProvider or SizeFieldContext change.
#define REBAY_PLUGIN_ABI_VERSION 1u
#define REBAY_PLUGIN_ENTRY_NAME "rebay_plugin_register"

namespace rebay::plugin {

// Return codes of the entry point.
inline constexpr int kRegistered = 0;
inline constexpr int kAbiMismatch = 1;
inline constexpr int kRegistrationFailed = 2;

// Sizes of the types that cross the boundary and the standard library's string ABI: a cheap check
// that host and plug-in agree on layouts beyond what the version number promises.
constexpr std::uint32_t layout_fingerprint() {
  std::uint32_t h = 2166136261u;
  const std::size_t sizes[] = {sizeof(std::string), sizeof(std::function<void()>),
                               sizeof(std::shared_ptr<int>), sizeof(ParamTable),
                               sizeof(ParamSpec), sizeof(SizeFieldProvider),
                               sizeof(SizeFieldRegistry), sizeof(SizeFieldContext),
                               sizeof(Vec2), alignof(Vec2)
#ifdef _GLIBCXX_USE_CXX11_ABI
                               , static_cast<std::size_t>(_GLIBCXX_USE_CXX11_ABI) + 1000
#endif
  };
  for (const std::size_t s : sizes) h = (h ^ static_cast<std::uint32_t>(s)) * 16777619u;
  return h;
}

// The entry point's type (what dlsym returns).
using EntryPoint = int (*)(std::uint32_t host_abi, std::uint32_t host_layout,
                           std::uint32_t* plugin_abi, std::uint32_t* plugin_layout,
                           void* registry, char* message, std::size_t message_size);

namespace detail {
inline int run_registration(std::uint32_t host_abi, std::uint32_t host_layout,
                            std::uint32_t* plugin_abi, std::uint32_t* plugin_layout,
                            void* registry, char* message, std::size_t message_size,
                            void (*register_providers)(SizeFieldRegistry&)) {
  if (plugin_abi) *plugin_abi = REBAY_PLUGIN_ABI_VERSION;
  if (plugin_layout) *plugin_layout = layout_fingerprint();
  if (host_abi != REBAY_PLUGIN_ABI_VERSION || host_layout != layout_fingerprint() || !registry)
    return kAbiMismatch;
  try {
    register_providers(*static_cast<SizeFieldRegistry*>(registry));
    return kRegistered;
  } catch (const std::exception& e) {
    if (message && message_size > 0) {
      std::strncpy(message, e.what(), message_size - 1);
      message[message_size - 1] = '\0';
    }
    return kRegistrationFailed;
  }
}
}  // namespace detail

}  // namespace rebay::plugin

#define REBAY_PLUGIN(register_function)                                                         \
  extern "C" __attribute__((visibility("default"))) int rebay_plugin_register(                  \
      std::uint32_t host_abi, std::uint32_t host_layout, std::uint32_t* plugin_abi,             \
      std::uint32_t* plugin_layout, void* registry, char* message, std::size_t message_size) {  \
    return ::rebay::plugin::detail::run_registration(host_abi, host_layout, plugin_abi,         \
                                                     plugin_layout, registry, message,          \
                                                     message_size, register_function);          \
  }
