// case.toml -> ParamTable, with toml++ (the only file that includes it).
//
// Every value keeps its source place (file, line, column), so that any later check can say
// "case.toml:12:5: size.h: must be > 0". TOML types map to ParamTable types; an array of equal-length
// numeric arrays ([[x, y], ...]) becomes one flat list of numbers (rows concatenated), whose row
// length the reader checks.
#pragma once

#include <filesystem>
#include <string_view>

#include "core/params.hpp"

namespace rebay {

// Parses a TOML file. A syntax error is a rebay::Error "file:line:column: message".
ParamTable parse_toml_file(const std::filesystem::path& path);
// The same from text; `source` names it in messages and locations.
ParamTable parse_toml_text(std::string_view text, const std::string& source);

}  // namespace rebay
