#include "io/selig_reader.hpp"

#include "core/error.hpp"
#include "io/text_lines.hpp"

namespace rebay {

SeligAirfoil parse_selig(std::string_view text, const std::string& source) {
  SeligAirfoil foil;
  std::size_t start = 0, number = 0;
  bool have_name = false;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    ++number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!have_name) {
      if (line.find_first_not_of(" \t") != std::string_view::npos) {
        foil.name = std::string(line.substr(line.find_first_not_of(" \t")));
        have_name = true;
      }
    } else {
      const auto fields = split_fields(line);
      if (!fields.empty()) {
        REBAY_CHECK(fields.size() == 2, source << ":" << number << ": expected 'x y', found " << fields.size()
                                               << " fields");
        double x = 0, y = 0;
        REBAY_CHECK(parse_double(fields[0], x) && parse_double(fields[1], y),
                    source << ":" << number << ": '" << std::string(line) << "' is not two finite numbers");
        REBAY_CHECK(foil.points.empty() || x <= 1.5 || foil.points.size() > 1,
                    source << ":" << number << ": this looks like a Lednicer-format header (point counts); "
                                               "convert the file to Selig format");
        foil.points.emplace_back(x, y);
      }
    }
    if (end == text.size()) break;
    start = end + 1;
  }
  REBAY_CHECK(have_name, source << ": empty file; a Selig airfoil starts with a name line");
  REBAY_CHECK(foil.points.size() >= 3, source << ": " << foil.points.size() << " points; an airfoil needs at least 3");
  return foil;
}

SeligAirfoil read_selig_file(const std::filesystem::path& path) {
  return parse_selig(read_text_file(path), path.string());
}

}  // namespace rebay
