#include "core/error.hpp"

namespace rebay::detail {

void throw_check_failure(const char* condition, const char* file, int line,
                         const std::string& message) {
  std::ostringstream out;
  out << message;
#ifndef NDEBUG
  out << " [check '" << condition << "' failed at " << file << ":" << line << "]";
#else
  (void)condition;
  (void)file;
  (void)line;
#endif
  throw Error(out.str());
}

}  // namespace rebay::detail
