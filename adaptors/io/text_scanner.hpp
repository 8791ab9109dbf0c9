// TextScanner: reads a whole mesh file into memory and hands out tokens, lines and (for binary
// sections) raw values, keeping the line number so every error names the file and the line:
//
//   mesh.msh:42: expected 12 nodes in $Nodes, the file ends after 7 (truncated file?)
//
// Used by the SU2 and Gmsh readers. Tokens are whitespace-separated; numbers are parsed with
// std::from_chars (exact, locale-independent).
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

namespace rebay::io {

class TextScanner {
 public:
  explicit TextScanner(std::filesystem::path path);

  const std::filesystem::path& path() const { return path_; }
  // The line of the last token or line read (1-based; 0 before anything was read).
  int line() const { return token_line_; }

  // True when only whitespace remains.
  bool at_end();
  // Next whitespace-separated token; an error at the end of the file (naming `what`).
  std::string_view token(std::string_view what);
  // The next token without consuming it (empty at the end of the file).
  std::string_view peek_token();
  // The next token as a number; an error naming `what` if it is not one.
  std::int64_t integer(std::string_view what);
  double real(std::string_view what);
  // A "quoted string" (Gmsh names); an unquoted token is accepted as is.
  std::string quoted(std::string_view what);
  // The rest of the current line (after the last token), without the newline; moves to the next line.
  std::string_view rest_of_line();
  // The next line (without the newline), or nullopt at the end of the file.
  std::optional<std::string_view> next_line();

  // Binary sections (Gmsh binary): raw little-endian values at the current position.
  // Newlines inside binary data still count as lines (as a text editor shows them), and errors
  // also name the byte offset once binary mode is on.
  template <class T>
  T raw(std::string_view what) {
    if (pos_ + sizeof(T) > data_.size()) fail_eof(what);
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    for (std::size_t k = 0; k < sizeof(T); ++k) line_ += data_[pos_ + k] == '\n' ? 1 : 0;
    pos_ += sizeof(T);
    token_line_ = line_;
    return v;
  }
  std::size_t offset() const { return pos_; }
  void set_binary(bool on) { binary_ = on; }
  // Consumes the rest of the current line including its newline (before binary data).
  void skip_line_end();
  // Moves past the next occurrence of `marker` (skipping an unknown section); false if none.
  bool skip_past(std::string_view marker);

  // Throws rebay::Error "<file>:<line>: <message>".
  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void fail_eof(std::string_view what) const;

 private:
  void skip_space();

  std::filesystem::path path_;
  std::string data_;
  std::size_t pos_ = 0;
  int line_ = 1;        // line of pos_
  int token_line_ = 0;  // line of the last token
  bool binary_ = false;
};

// fail() with a streamed message.
#define REBAY_SCAN_FAIL(scanner, message_stream)   \
  do {                                             \
    std::ostringstream rebay_scan_stream_;         \
    rebay_scan_stream_ << message_stream;          \
    (scanner).fail(rebay_scan_stream_.str());      \
  } while (false)

}  // namespace rebay::io
