// A plug-in that reports another ABI version (as one built against a future rebay would).
#include <cstddef>
#include <cstdint>

extern "C" __attribute__((visibility("default"))) int rebay_plugin_register(
    std::uint32_t, std::uint32_t, std::uint32_t* plugin_abi, std::uint32_t* plugin_layout, void*,
    char*, std::size_t) {
  *plugin_abi = 999;
  *plugin_layout = 0;
  return 1;
}
