// The `openvdb` size field: a FloatGrid of sizes h read from a .vdb file, sampled in world space by
// OpenVDB's trilinear sampler (tools::GridSampler with tools::BoxSampler) in the plane z = 0.
// Outside the grid's active voxels the stored values apply, i.e. the grid's background value.
//
// Thread safety follows OpenVDB's rules for accessors: every thread samples through its own
// ValueAccessor and GridSampler (PerThreadCache), created on the thread's first query.
#pragma once

#include <filesystem>
#include <string>

#include "size/size_field.hpp"

namespace rebay {

// Reads grid `grid_name` of `file`. Errors (rebay::Error, without a case key; the provider adds it):
// the file is missing or not a .vdb, no grid has that name (the message lists the names present),
// the grid is not a FloatGrid (the message says its type), or a value (active, inactive or the
// background) is not positive and finite.
SizeFieldPtr read_vdb_size_field(const std::filesystem::path& file, const std::string& grid_name = "h");

// Calls openvdb::initialize() once (thread-safe); every rebay function that uses OpenVDB calls it.
void ensure_openvdb_initialized();

}  // namespace rebay
