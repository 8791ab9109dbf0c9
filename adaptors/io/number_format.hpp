// Number formatting for the text writers: the shortest decimal that reads back as the same double
// (std::to_chars), so ASCII round trips are exact.
#pragma once

#include <charconv>
#include <cstdint>
#include <string>

namespace rebay::io {

inline void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, r.ptr);
}

inline void append_number(std::string& out, std::int64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, r.ptr);
}

inline void append_number(std::string& out, int v) { append_number(out, static_cast<std::int64_t>(v)); }

}  // namespace rebay::io
