#include "io/points_reader.hpp"

#include <string>

#include "core/error.hpp"
#include "io/text_lines.hpp"

namespace rebay {

std::vector<Vec2> parse_points(std::string_view text, std::string_view source) {
  std::vector<Vec2> points;
  std::size_t line_number = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const auto fields = split_fields(line);
    if (!fields.empty()) {
      REBAY_CHECK(fields.size() == 2, source << ":" << line_number << ": expected two numbers 'x y', found "
                                             << fields.size() << " field(s): '" << std::string(line) << "'");
      double x = 0, y = 0;
      for (int k = 0; k < 2; ++k) {
        double& value = k == 0 ? x : y;
        REBAY_CHECK(parse_double(fields[k], value),
                    source << ":" << line_number << ": '" << std::string(fields[k])
                           << "' is not a finite number (expected a coordinate such as 0.5 or -1e-3)");
      }
      points.emplace_back(x, y);
    }
    if (end == text.size()) break;
    start = end + 1;
  }
  return points;
}

std::vector<Vec2> read_points_file(const std::filesystem::path& path) {
  return parse_points(read_text_file(path), path.string());
}

}  // namespace rebay
