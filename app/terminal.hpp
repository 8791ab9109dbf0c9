// Progress display: a single updating line on a terminal, nothing otherwise (plain logs).
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

#include <unistd.h>

namespace rebay::app {

class Progress {
 public:
  explicit Progress(std::string label) : label_(std::move(label)), start_(std::chrono::steady_clock::now()),
                                         tty_(isatty(fileno(stderr)) != 0) {}
  ~Progress() { finish(); }
  // Shows `text` after the label once more than a second has passed (and at most 10 times a second).
  void update(const std::string& text) {
    if (!tty_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    std::fprintf(stderr, "\r%s: %s\033[K", label_.c_str(), text.c_str());
    shown_ = true;
  }
  void finish() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
    shown_ = false;
  }

 private:
  std::string label_;
  std::chrono::steady_clock::time_point start_, last_{};
  bool tty_;
  bool shown_ = false;
};

}  // namespace rebay::app
