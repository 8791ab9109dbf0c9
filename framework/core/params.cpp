#include "core/params.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace rebay {

std::string to_string(const SourceLocation& location) {
  std::string out = location.file;
  if (location.line > 0) {
    out += out.empty() ? "line " : ":";
    out += std::to_string(location.line);
    if (location.column > 0) {
      out += ':';
      out += std::to_string(location.column);
    }
  }
  return out;
}

const char* to_string(ParamType type) {
  switch (type) {
    case ParamType::Double: return "number";
    case ParamType::Integer: return "integer";
    case ParamType::Bool: return "boolean";
    case ParamType::String: return "string";
    case ParamType::DoubleList: return "list of numbers";
    case ParamType::StringList: return "list of strings";
    case ParamType::Table: return "table";
    case ParamType::TableList: return "list of tables";
  }
  return "?";
}

ParamType type_of(const ParamValue& value) {
  static constexpr ParamType kTypes[] = {ParamType::Double,     ParamType::Integer,
                                         ParamType::Bool,       ParamType::String,
                                         ParamType::DoubleList, ParamType::StringList,
                                         ParamType::Table,      ParamType::TableList};
  return kTypes[value.index()];
}

namespace {

std::string number_text(double v) {
  std::ostringstream out;
  out.precision(15);
  out << v;
  return out.str();
}

struct ValuePrinter {
  std::string operator()(double v) const { return number_text(v); }
  std::string operator()(std::int64_t v) const { return std::to_string(v); }
  std::string operator()(bool v) const { return v ? "true" : "false"; }
  std::string operator()(const std::string& v) const { return "\"" + v + "\""; }
  std::string operator()(const std::vector<double>& v) const {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i == 8) {
        out += ", ... (" + std::to_string(v.size()) + " numbers)";
        break;
      }
      out += (i ? ", " : "") + number_text(v[i]);
    }
    return out + "]";
  }
  std::string operator()(const std::vector<std::string>& v) const {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", \"" : "\"") + v[i] + "\"";
    return out + "]";
  }
  std::string operator()(const ParamTablePtr&) const { return "{...}"; }
  std::string operator()(const std::vector<ParamTablePtr>& v) const {
    std::string out = "[";
    out += std::to_string(v.size());
    out += " tables]";
    return out;
  }
};

// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + cost});
      diagonal = up;
    }
  }
  return row[b.size()];
}

bool type_accepts(ParamType expected, ParamType actual) {
  return expected == actual || (expected == ParamType::Double && actual == ParamType::Integer);
}

}  // namespace

std::string to_string(const ParamValue& value) { return std::visit(ValuePrinter{}, value); }

std::string closest_match(std::string_view word, std::span<const std::string> candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) best_distance = d, best = c;
  }
  return best;
}

ParamSpec ParamSpec::required_param(std::string key, ParamType type, std::string help) {
  return ParamSpec{std::move(key), type, true, std::nullopt, std::move(help)};
}
ParamSpec ParamSpec::optional_param(std::string key, ParamType type, std::string help) {
  return ParamSpec{std::move(key), type, false, std::nullopt, std::move(help)};
}
ParamSpec ParamSpec::with_default(std::string key, ParamValue value, std::string help) {
  const ParamType type = type_of(value);
  return ParamSpec{std::move(key), type, false, std::move(value), std::move(help)};
}

ParamTable& ParamTable::set(std::string key, ParamValue value, SourceLocation location) {
  for (Entry& e : entries_) {
    if (e.key == key) {
      e.value = std::move(value);
      e.location = std::move(location);
      return *this;
    }
  }
  entries_.push_back(Entry{std::move(key), std::move(value), std::move(location)});
  return *this;
}

ParamTable& ParamTable::set(std::string key, ParamTable table, SourceLocation location) {
  if (table.path_.empty()) table.path_ = qualified(key);
  if (table.location_.file.empty() && table.location_.line == 0) table.location_ = location;
  return set(std::move(key), ParamValue(std::make_shared<const ParamTable>(std::move(table))),
             std::move(location));
}

bool ParamTable::erase(std::string_view key) {
  const auto it = std::find_if(entries_.begin(), entries_.end(),
                               [&](const Entry& e) { return e.key == key; });
  if (it == entries_.end()) return false;
  entries_.erase(it);
  return true;
}

std::string ParamTable::qualified(std::string_view key) const {
  if (path_.empty()) return std::string(key);
  return path_ + "." + std::string(key);
}

const ParamTable::Entry* ParamTable::find(std::string_view key) const {
  for (const Entry& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

const SourceLocation& ParamTable::location_of(std::string_view key) const {
  const Entry* e = find(key);
  return e ? e->location : location_;
}

void ParamTable::fail(std::string_view key, std::string_view message) const {
  const std::string where = to_string(location_of(key));
  REBAY_FAIL((where.empty() ? "" : where + ": ") << qualified(key) << ": " << message);
}

void ParamTable::fail_table(std::string_view message) const {
  const std::string where = to_string(location_);
  const std::string name = path_.empty() ? std::string("(top level)") : path_;
  REBAY_FAIL((where.empty() ? "" : where + ": ") << name << ": " << message);
}

const ParamTable::Entry& ParamTable::entry_or_fail(std::string_view key) const {
  const Entry* e = find(key);
  if (!e) fail_table("the key '" + std::string(key) + "' is required but missing");
  return *e;
}

void ParamTable::fail_type(const Entry& entry, ParamType expected) const {
  fail(entry.key, std::string("must be a ") + to_string(expected) + ", got a " +
                      to_string(type_of(entry.value)) + " (" + to_string(entry.value) + ")");
}

double ParamTable::get_double(std::string_view key) const {
  const Entry& e = entry_or_fail(key);
  if (const double* v = std::get_if<double>(&e.value)) return *v;
  if (const std::int64_t* v = std::get_if<std::int64_t>(&e.value)) return static_cast<double>(*v);
  fail_type(e, ParamType::Double);
}
double ParamTable::get_double(std::string_view key, double fallback) const {
  return contains(key) ? get_double(key) : fallback;
}

std::int64_t ParamTable::get_integer(std::string_view key) const {
  const Entry& e = entry_or_fail(key);
  if (const std::int64_t* v = std::get_if<std::int64_t>(&e.value)) return *v;
  fail_type(e, ParamType::Integer);
}
std::int64_t ParamTable::get_integer(std::string_view key, std::int64_t fallback) const {
  return contains(key) ? get_integer(key) : fallback;
}

bool ParamTable::get_bool(std::string_view key) const {
  const Entry& e = entry_or_fail(key);
  if (const bool* v = std::get_if<bool>(&e.value)) return *v;
  fail_type(e, ParamType::Bool);
}
bool ParamTable::get_bool(std::string_view key, bool fallback) const {
  return contains(key) ? get_bool(key) : fallback;
}

const std::string& ParamTable::get_string(std::string_view key) const {
  const Entry& e = entry_or_fail(key);
  if (const std::string* v = std::get_if<std::string>(&e.value)) return *v;
  fail_type(e, ParamType::String);
}
std::string ParamTable::get_string(std::string_view key, std::string_view fallback) const {
  return contains(key) ? get_string(key) : std::string(fallback);
}

const std::vector<double>& ParamTable::get_doubles(std::string_view key) const {
  const Entry& e = entry_or_fail(key);
  if (const auto* v = std::get_if<std::vector<double>>(&e.value)) return *v;
  fail_type(e, ParamType::DoubleList);
}

const std::vector<std::string>& ParamTable::get_strings(std::string_view key) const {
  const Entry& e = entry_or_fail(key);
  if (const auto* v = std::get_if<std::vector<std::string>>(&e.value)) return *v;
  fail_type(e, ParamType::StringList);
}

const ParamTable& ParamTable::get_table(std::string_view key) const {
  const Entry& e = entry_or_fail(key);
  if (const auto* v = std::get_if<ParamTablePtr>(&e.value); v && *v) return **v;
  fail_type(e, ParamType::Table);
}

const std::vector<ParamTablePtr>& ParamTable::get_tables(std::string_view key) const {
  const Entry& e = entry_or_fail(key);
  if (const auto* v = std::get_if<std::vector<ParamTablePtr>>(&e.value)) return *v;
  fail_type(e, ParamType::TableList);
}

double ParamTable::get_positive(std::string_view key) const {
  const double v = get_double(key);
  if (!(v > 0.0) || !std::isfinite(v))
    fail(key, "must be a finite number > 0, got " + to_string(find(key)->value));
  return v;
}
double ParamTable::get_positive(std::string_view key, double fallback) const {
  return contains(key) ? get_positive(key) : fallback;
}

std::filesystem::path ParamTable::get_existing_file(std::string_view key, const std::filesystem::path& base_dir) const {
  const std::filesystem::path file = get_string(key);
  const std::filesystem::path path = file.is_absolute() ? file : base_dir / file;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    fail(key, "the file '" + file.string() + "' does not exist (tried " +
                  std::filesystem::absolute(path, ec).string() + ")");
  return path;
}

void ParamTable::validate(std::span<const ParamSpec> specs) const {
  std::vector<std::string> known;
  known.reserve(specs.size());
  for (const ParamSpec& s : specs) known.push_back(s.key);
  for (const Entry& e : entries_) {
    const auto spec = std::find_if(specs.begin(), specs.end(),
                                   [&](const ParamSpec& s) { return s.key == e.key; });
    if (spec == specs.end()) {
      std::string message = "unknown key";
      const std::string suggestion = closest_match(e.key, known);
      if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
      message += " (known keys:";
      for (const std::string& k : known) message += " " + k;
      fail(e.key, message + ")");
    }
    if (!type_accepts(spec->type, type_of(e.value))) fail_type(e, spec->type);
  }
  for (const ParamSpec& s : specs)
    if (s.required && !contains(s.key))
      fail_table("the key '" + s.key + "' (" + to_string(s.type) + ": " + s.help +
                 ") is required but missing");
}

ParamTable ParamTable::with_defaults(std::span<const ParamSpec> specs) const {
  ParamTable out = *this;
  for (const ParamSpec& s : specs)
    if (s.default_value && !contains(s.key)) out.entries_.push_back(Entry{s.key, *s.default_value, {}});
  return out;
}

}  // namespace rebay
