// A case directory: `case.toml` and the files it names. load_case() reads and validates the whole
// file before any work (unknown keys suggest the closest known one, wrong types and out-of-range
// values name the key, the line and what is allowed, missing files name the key and the path
// tried) and turns it into plain option structs. cases/README.md documents every key.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "mesh/domain.hpp"
#include "rebay/mesher.hpp"

namespace rebay {

struct OutputOptions {
  std::filesystem::path directory;        // absolute; default <case>/output
  std::vector<std::string> formats{"vtu"};  // vtu, su2, msh
  bool previews = true;                   // PNG previews where the command makes them
};

struct CaseConfig {
  std::filesystem::path directory;  // the case directory (absolute)
  std::filesystem::path file;       // its case.toml
  std::string name;                 // [case] name, default: the directory's name
  int dimension = 2;
  ParamTable root;                  // the whole file, for sections read by other modules
  Domain domain;                    // [geometry], 2D
  ParamTable size;                  // [size]: a size-field table for the registry
  MesherOptions mesher;             // [mesher]
  OutputOptions output;             // [output]

  // A section of the file (empty table if absent), for the modules that own it.
  const ParamTable& section(const std::string& section_name) const;
};

// Reads CASE_DIR/case.toml (or the given .toml file). Throws rebay::Error with file:line:column.
CaseConfig load_case(const std::filesystem::path& case_dir_or_file);

// The geometry section alone, for tests and other front ends.
Domain build_domain(const ParamTable& geometry, const std::filesystem::path& base_dir);

// The sections and keys load_case() accepts, for `rebay check` listings and the docs test.
std::vector<std::string> known_sections();

}  // namespace rebay
