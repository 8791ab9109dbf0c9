#include "config/toml_params.hpp"

#include <toml++/toml.h>

#include <sstream>

#include "core/error.hpp"

namespace rebay {

namespace {

SourceLocation location_of(const toml::node& node, const std::string& file) {
  const toml::source_region& r = node.source();
  return {file, static_cast<int>(r.begin.line), static_cast<int>(r.begin.column)};
}

std::string where(const SourceLocation& l) { return to_string(l); }

ParamTable convert_table(const toml::table& table, const std::string& path, const std::string& file);

ParamValue convert_array(const toml::array& array, const std::string& key_path, const std::string& file) {
  if (array.empty()) return ParamValue(std::vector<double>{});
  const toml::node& first = *array.get(0);
  if (first.is_number()) {
    std::vector<double> values;
    for (const toml::node& n : array) {
      REBAY_CHECK(n.is_number(), where(location_of(n, file)) << ": " << key_path
                                                             << ": a list of numbers cannot hold a "
                                                             << n.type());
      values.push_back(n.is_integer() ? static_cast<double>(n.as_integer()->get()) : n.as_floating_point()->get());
    }
    return values;
  }
  if (first.is_string()) {
    std::vector<std::string> values;
    for (const toml::node& n : array) {
      REBAY_CHECK(n.is_string(), where(location_of(n, file)) << ": " << key_path
                                                             << ": a list of strings cannot hold a " << n.type());
      values.push_back(n.as_string()->get());
    }
    return values;
  }
  if (first.is_table()) {
    std::vector<ParamTablePtr> tables;
    for (std::size_t i = 0; i < array.size(); ++i) {
      const toml::node& n = *array.get(i);
      REBAY_CHECK(n.is_table(), where(location_of(n, file)) << ": " << key_path << ": expected a table");
      const std::string sub = key_path + "[" + std::to_string(i + 1) + "]";
      tables.push_back(std::make_shared<const ParamTable>(convert_table(*n.as_table(), sub, file)));
    }
    return tables;
  }
  if (first.is_array()) {
    // Rows of numbers, all the same length: flattened.
    std::vector<double> values;
    std::size_t row_length = 0;
    for (std::size_t i = 0; i < array.size(); ++i) {
      const toml::node& n = *array.get(i);
      const toml::array* row = n.as_array();
      REBAY_CHECK(row != nullptr, where(location_of(n, file)) << ": " << key_path << ": expected a row like [x, y]");
      if (i == 0) row_length = row->size();
      REBAY_CHECK(row->size() == row_length && row_length > 0,
                  where(location_of(n, file)) << ": " << key_path << ": row " << i + 1 << " has "
                                              << row->size() << " numbers, the first row has " << row_length);
      for (const toml::node& x : *row) {
        REBAY_CHECK(x.is_number(), where(location_of(x, file)) << ": " << key_path << ": row " << i + 1
                                                               << " holds a " << x.type() << ", not a number");
        values.push_back(x.is_integer() ? static_cast<double>(x.as_integer()->get()) : x.as_floating_point()->get());
      }
    }
    return values;
  }
  REBAY_FAIL(where(location_of(first, file)) << ": " << key_path << ": unsupported list of " << first.type());
}

ParamTable convert_table(const toml::table& table, const std::string& path, const std::string& file) {
  ParamTable out(path, location_of(table, file));
  for (const auto& [key, node] : table) {
    const std::string name(key.str());
    const std::string key_path = path.empty() ? name : path + "." + name;
    const SourceLocation loc = location_of(node, file);
    if (node.is_table()) {
      out.set(name, convert_table(*node.as_table(), key_path, file), loc);
    } else if (node.is_array()) {
      out.set(name, convert_array(*node.as_array(), key_path, file), loc);
    } else if (node.is_integer()) {
      out.set(name, static_cast<std::int64_t>(node.as_integer()->get()), loc);
    } else if (node.is_floating_point()) {
      out.set(name, node.as_floating_point()->get(), loc);
    } else if (node.is_boolean()) {
      out.set(name, node.as_boolean()->get(), loc);
    } else if (node.is_string()) {
      out.set(name, std::string(node.as_string()->get()), loc);
    } else {
      REBAY_FAIL(where(loc) << ": " << key_path << ": dates and times are not accepted here");
    }
  }
  return out;
}

}  // namespace

ParamTable parse_toml_text(std::string_view text, const std::string& source) {
  try {
    const toml::table root = toml::parse(text, source);
    return convert_table(root, "", source);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    REBAY_FAIL(source << ":" << b.line << ":" << b.column << ": " << e.description());
  }
}

ParamTable parse_toml_file(const std::filesystem::path& path) {
  std::error_code ec;
  REBAY_CHECK(std::filesystem::is_regular_file(path, ec), path.string() << ": no such file");
  try {
    const toml::table root = toml::parse_file(path.string());
    return convert_table(root, "", path.string());
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    REBAY_FAIL(path.string() << ":" << b.line << ":" << b.column << ": " << e.description());
  }
}

}  // namespace rebay
