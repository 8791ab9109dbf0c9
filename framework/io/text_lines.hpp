// Reading plain-text inputs line by line with exact error places ("file:line: message").
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace rebay {

// The whole file as text; a clear Error if it cannot be read.
std::string read_text_file(const std::filesystem::path& path);

// Splits on whitespace, dropping everything from the first '#'.
std::vector<std::string_view> split_fields(std::string_view line);

// Parses a finite double in full (no trailing characters); false otherwise.
bool parse_double(std::string_view text, double& value);
bool parse_int(std::string_view text, long long& value);

}  // namespace rebay
