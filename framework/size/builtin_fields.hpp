// The size-field providers that need nothing beyond the framework: uniform, min, distance.
// (adaptors/size/register_size_fields.hpp adds background_mesh, formula, openvdb and plugin, and is
// what the app calls.)
#pragma once

#include "size/registry.hpp"

namespace rebay {

void register_framework_size_fields(SizeFieldRegistry& registry);

}  // namespace rebay
