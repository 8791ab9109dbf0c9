// rebay::Error and REBAY_CHECK: always-on checks that stop and say why.
//
//   REBAY_CHECK(n >= 3, "polygon '" << name << "' has " << n << " points; at least 3 are needed");
//
// throws rebay::Error with the message, the failed condition and the source place.
// REBAY_ASSERT is the debug-only variant for hot loops.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace rebay {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

namespace detail {
[[noreturn]] void throw_check_failure(const char* condition, const char* file, int line,
                                      const std::string& message);
}  // namespace detail

}  // namespace rebay

#define REBAY_CHECK(condition, message_stream)                                              \
  do {                                                                                      \
    if (!(condition)) {                                                                     \
      std::ostringstream rebay_check_stream_;                                               \
      rebay_check_stream_ << message_stream;                                                \
      ::rebay::detail::throw_check_failure(#condition, __FILE__, __LINE__,                  \
                                           rebay_check_stream_.str());                      \
    }                                                                                       \
  } while (false)

#define REBAY_FAIL(message_stream)                                                          \
  do {                                                                                      \
    std::ostringstream rebay_check_stream_;                                                 \
    rebay_check_stream_ << message_stream;                                                  \
    throw ::rebay::Error(rebay_check_stream_.str());                                        \
  } while (false)

#ifdef NDEBUG
#define REBAY_ASSERT(condition) ((void)0)
#else
#define REBAY_ASSERT(condition) REBAY_CHECK(condition, "internal invariant violated")
#endif
