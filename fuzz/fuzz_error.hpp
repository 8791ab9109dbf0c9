// What a fuzz target accepts: rebay::Error with a user message is a clean refusal; an internal
// invariant failure, any other exception, a crash or a sanitizer report is a bug (abort, so that
// libFuzzer and the replay driver both stop with the input).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "core/error.hpp"

namespace rebay::fuzz {

template <class F>
void run_expecting_clean_errors(const char* target, F&& f) {
  try {
    f();
  } catch (const Error& e) {
    const std::string what = e.what();
    // Internal errors start with "internal" (REBAY_ASSERT: "internal invariant violated"); user
    // messages start with the source's name, so an input quoting those words cannot trigger this.
    if (what.rfind("internal", 0) == 0 || what.empty()) {
      std::fprintf(stderr, "%s: internal error: %s\n", target, e.what());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: exception other than rebay::Error: %s\n", target, e.what());
    std::abort();
  }
}

[[noreturn]] inline void fail(const char* target, const std::string& why) {
  std::fprintf(stderr, "%s: %s\n", target, why.c_str());
  std::abort();
}

}  // namespace rebay::fuzz
