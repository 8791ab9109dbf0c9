#include "io/text_scanner.hpp"

#include <cerrno>
#include <charconv>
#include <fstream>
#include <iterator>

#include "core/error.hpp"

namespace rebay::io {

namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
}  // namespace

TextScanner::TextScanner(std::filesystem::path path) : path_(std::move(path)) {
  std::ifstream in(path_, std::ios::binary);
  REBAY_CHECK(in.is_open(), "cannot open '" << path_.string() << "': " << std::strerror(errno));
  data_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  REBAY_CHECK(!in.bad(), "cannot read '" << path_.string() << "'");
}

void TextScanner::fail(const std::string& message) const {
  std::string where = path_.string() + ":" + std::to_string(token_line_ > 0 ? token_line_ : line_);
  if (binary_) where += " (byte " + std::to_string(pos_) + ")";
  throw Error(where + ": " + message);
}

void TextScanner::fail_eof(std::string_view what) const {
  // The last line of the file (not the empty one after its final newline).
  const int last = (!data_.empty() && data_.back() == '\n' && line_ > 1) ? line_ - 1 : line_;
  std::string where = path_.string() + ":" + std::to_string(last);
  if (binary_) where += " (byte " + std::to_string(pos_) + ")";
  throw Error(where + ": the file ends where " + std::string(what) + " was expected (truncated file?)");
}

void TextScanner::skip_line_end() {
  while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
  if (pos_ < data_.size()) {
    ++pos_;
    ++line_;
  }
}

bool TextScanner::skip_past(std::string_view marker) {
  const std::size_t at = data_.find(marker, pos_);
  if (at == std::string::npos) return false;
  for (std::size_t k = pos_; k < at + marker.size(); ++k) line_ += data_[k] == '\n' ? 1 : 0;
  pos_ = at + marker.size();
  token_line_ = line_;
  return true;
}

void TextScanner::skip_space() {
  while (pos_ < data_.size() && is_space(data_[pos_])) {
    if (data_[pos_] == '\n') ++line_;
    ++pos_;
  }
}

bool TextScanner::at_end() {
  skip_space();
  return pos_ >= data_.size();
}

std::string_view TextScanner::token(std::string_view what) {
  skip_space();
  if (pos_ >= data_.size()) fail_eof(what);
  const std::size_t begin = pos_;
  while (pos_ < data_.size() && !is_space(data_[pos_])) ++pos_;
  token_line_ = line_;
  return std::string_view(data_).substr(begin, pos_ - begin);
}

std::string_view TextScanner::peek_token() {
  skip_space();
  std::size_t end = pos_;
  while (end < data_.size() && !is_space(data_[end])) ++end;
  return std::string_view(data_).substr(pos_, end - pos_);
}

std::int64_t TextScanner::integer(std::string_view what) {
  const std::string_view t = token(what);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size())
    REBAY_SCAN_FAIL(*this, "expected an integer (" << what << "), found '" << t << "'"
                               << (t.starts_with("$") ? ": the section ends before its counts say it should" : ""));
  return v;
}

double TextScanner::real(std::string_view what) {
  std::string_view t = token(what);
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);  // from_chars does not take a '+'
  double v = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size())
    REBAY_SCAN_FAIL(*this, "expected a number (" << what << "), found '" << t << "'"
                               << (t.starts_with("$") ? ": the section ends before its counts say it should" : ""));
  return v;
}

std::string TextScanner::quoted(std::string_view what) {
  skip_space();
  if (pos_ >= data_.size()) fail_eof(what);
  if (data_[pos_] != '"') return std::string(token(what));
  token_line_ = line_;
  const std::size_t begin = ++pos_;
  while (pos_ < data_.size() && data_[pos_] != '"' && data_[pos_] != '\n') ++pos_;
  if (pos_ >= data_.size() || data_[pos_] != '"')
    REBAY_SCAN_FAIL(*this, "unterminated quoted string (" << what << ")");
  return data_.substr(begin, pos_++ - begin);
}

std::string_view TextScanner::rest_of_line() {
  const std::size_t begin = pos_;
  while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
  std::size_t end = pos_;
  if (pos_ < data_.size()) {
    ++pos_;
    ++line_;
  }
  while (end > begin && is_space(data_[end - 1])) --end;
  std::size_t b = begin;
  while (b < end && is_space(data_[b])) ++b;
  return std::string_view(data_).substr(b, end - b);
}

std::optional<std::string_view> TextScanner::next_line() {
  if (pos_ >= data_.size()) return std::nullopt;
  token_line_ = line_;
  const std::size_t begin = pos_;
  while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
  std::size_t end = pos_;
  if (pos_ < data_.size()) {
    ++pos_;
    ++line_;
  }
  if (end > begin && data_[end - 1] == '\r') --end;
  return std::string_view(data_).substr(begin, end - begin);
}

}  // namespace rebay::io
