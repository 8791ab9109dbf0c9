// A small reader of fuzzer bytes (integers in a range, booleans), so that the same fuzz targets
// build with libFuzzer (clang, REBAY_FUZZ=ON) and with the replay driver of the normal build.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace rebay::fuzz {

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return pos_ >= size_; }
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(byte() | (byte() << 8)); }
  // An integer in [lo, hi], from as few bytes as the range needs.
  int in_range(int lo, int hi) {
    const unsigned span = static_cast<unsigned>(hi - lo) + 1u;
    const unsigned v = span <= 256u ? byte() : u16();
    return lo + static_cast<int>(v % span);
  }
  double raw_double() {
    std::uint64_t bits = 0;
    for (int k = 0; k < 8; ++k) bits |= static_cast<std::uint64_t>(byte()) << (8 * k);
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace rebay::fuzz
