// Every built-in size-field provider, for the app and the tests:
//   uniform, min, distance          (framework/size/builtin_fields.hpp)
//   background_mesh, formula, openvdb, plugin   (here: they read files or use third-party parsers)
//
//   SizeFieldRegistry registry;
//   register_builtin_size_fields(registry);
//   SizeFieldPtr h = create_size_field(case_size_section, context, registry);
//   std::cout << registry.describe();   // `rebay fields`
#pragma once

#include "size/registry.hpp"

namespace rebay {

void register_builtin_size_fields(SizeFieldRegistry& registry);

}  // namespace rebay
