// ParamTable: a plain, typed key -> value table with the source place of every value.
//
// Providers (size fields, estimators, plug-ins) read their parameters from a ParamTable; they never
// see the case-file parser. The case parser converts toml++ tables into ParamTables and records for
// every value where it was written, so that any provider can report
//
//   case.toml:12:5: size.h: must be > 0, got -1
//
// Conventions
//   * A key's location is the place of its *value*: line and column (1-based) of the value's first
//     character (for a string, its opening quote). Column 0 means "unknown column", line 0 "unknown
//     line"; an empty file name means the value was not read from a file (set in code, a default).
//   * A table knows its own dotted path ("size", "size.fields[1]") for messages.
//   * Integers convert to doubles on reading (TOML `h = 1`), never the other way.
//   * Lists hold one type: doubles (integers converted), strings, or tables.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace rebay {

struct SourceLocation {
  std::string file;  // empty: not from a file
  int line = 0;      // 1-based; 0 unknown
  int column = 0;    // 1-based; 0 unknown
};
// "case.toml:12:5", "case.toml:12", "case.toml", or "" when nothing is known.
std::string to_string(const SourceLocation& location);

class ParamTable;
using ParamTablePtr = std::shared_ptr<const ParamTable>;

enum class ParamType { Double, Integer, Bool, String, DoubleList, StringList, Table, TableList };
// "number", "integer", "boolean", "string", "list of numbers", "list of strings", "table",
// "list of tables": the words an error message uses.
const char* to_string(ParamType type);

using ParamValue = std::variant<double, std::int64_t, bool, std::string, std::vector<double>,
                                std::vector<std::string>, ParamTablePtr, std::vector<ParamTablePtr>>;
ParamType type_of(const ParamValue& value);
// A short rendering for messages and listings: 0.3, 12, true, "h", [1, 2], {...}.
std::string to_string(const ParamValue& value);

// The self-description of one parameter: what `rebay fields` lists and what ParamTable::validate()
// checks. A parameter is required (no default), optional with a default, or optional without one.
struct ParamSpec {
  std::string key;
  ParamType type = ParamType::Double;
  bool required = false;
  std::optional<ParamValue> default_value;  // only for optional parameters
  std::string help;

  static ParamSpec required_param(std::string key, ParamType type, std::string help);
  static ParamSpec optional_param(std::string key, ParamType type, std::string help);
  static ParamSpec with_default(std::string key, ParamValue value, std::string help);
};

class ParamTable {
 public:
  struct Entry {
    std::string key;
    ParamValue value;
    SourceLocation location;
  };

  ParamTable() = default;
  explicit ParamTable(std::string path, SourceLocation location = {})
      : path_(std::move(path)), location_(std::move(location)) {}

  // ---- building (the case parser, tests, code that creates providers directly) ----
  // Adds or replaces a key. Chains: ParamTable("size").set("type", "uniform").set("h", 0.1).
  ParamTable& set(std::string key, ParamValue value, SourceLocation location = {});
  ParamTable& set(std::string key, const char* value, SourceLocation location = {}) {
    return set(std::move(key), ParamValue(std::string(value)), std::move(location));
  }
  // Exact overloads so that literals keep their type (0.1 a number, 3 an integer, true a boolean).
  ParamTable& set(std::string key, double value, SourceLocation location = {}) {
    return set(std::move(key), ParamValue(value), std::move(location));
  }
  ParamTable& set(std::string key, bool value, SourceLocation location = {}) {
    return set(std::move(key), ParamValue(value), std::move(location));
  }
  ParamTable& set(std::string key, int value, SourceLocation location = {}) {
    return set(std::move(key), ParamValue(static_cast<std::int64_t>(value)), std::move(location));
  }
  ParamTable& set(std::string key, std::int64_t value, SourceLocation location = {}) {
    return set(std::move(key), ParamValue(value), std::move(location));
  }
  ParamTable& set(std::string key, std::string value, SourceLocation location = {}) {
    return set(std::move(key), ParamValue(std::move(value)), std::move(location));
  }
  ParamTable& set(std::string key, ParamTable table, SourceLocation location = {});
  bool erase(std::string_view key);

  // ---- identity, for messages ----
  const std::string& path() const { return path_; }
  const SourceLocation& location() const { return location_; }
  void set_path(std::string path) { path_ = std::move(path); }
  // "size.h" for key "h" in table "size"; just "h" at the root.
  std::string qualified(std::string_view key) const;

  // ---- inspection ----
  bool contains(std::string_view key) const { return find(key) != nullptr; }
  const Entry* find(std::string_view key) const;
  const std::vector<Entry>& entries() const { return entries_; }
  // The location of the key's value; the table's own location if the key is absent.
  const SourceLocation& location_of(std::string_view key) const;

  // ---- typed reading; a missing required key or a wrong type is an Error naming both ----
  double get_double(std::string_view key) const;
  double get_double(std::string_view key, double fallback) const;
  std::int64_t get_integer(std::string_view key) const;
  std::int64_t get_integer(std::string_view key, std::int64_t fallback) const;
  bool get_bool(std::string_view key) const;
  bool get_bool(std::string_view key, bool fallback) const;
  const std::string& get_string(std::string_view key) const;
  std::string get_string(std::string_view key, std::string_view fallback) const;
  const std::vector<double>& get_doubles(std::string_view key) const;
  const std::vector<std::string>& get_strings(std::string_view key) const;
  const ParamTable& get_table(std::string_view key) const;
  const std::vector<ParamTablePtr>& get_tables(std::string_view key) const;

  // A finite number > 0 (the commonest constraint: sizes, lengths); otherwise an Error.
  double get_positive(std::string_view key) const;
  double get_positive(std::string_view key, double fallback) const;
  // A string naming an existing regular file; a relative name resolves against `base_dir` (the case
  // directory). Otherwise an Error "<table.key>: the file '<name>' does not exist (tried <absolute path>)".
  std::filesystem::path get_existing_file(std::string_view key, const std::filesystem::path& base_dir) const;

  // Throws rebay::Error "<location>: <table.key>: <message>".
  [[noreturn]] void fail(std::string_view key, std::string_view message) const;
  // The same, but for a message about the table as a whole: "<location>: <table>: <message>".
  [[noreturn]] void fail_table(std::string_view message) const;

  // Checks every key against `specs`: an unknown key is an Error that suggests the closest known
  // key; a wrong type names the expected one; a missing required key names the table. Integers
  // pass where numbers are expected.
  void validate(std::span<const ParamSpec> specs) const;
  // A copy with the defaults of absent optional parameters filled in (location: no file).
  ParamTable with_defaults(std::span<const ParamSpec> specs) const;

 private:
  const Entry& entry_or_fail(std::string_view key) const;
  [[noreturn]] void fail_type(const Entry& entry, ParamType expected) const;

  std::string path_;
  SourceLocation location_;
  std::vector<Entry> entries_;  // in insertion (file) order; tables are small
};

// The closest candidate to `word` by edit distance, or "" if none is reasonably close.
std::string closest_match(std::string_view word, std::span<const std::string> candidates);

}  // namespace rebay
