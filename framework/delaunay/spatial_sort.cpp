#include "delaunay/spatial_sort.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace rebay {

std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y, int bits) {
  // State machine over the four orientations of the curve: for each level, the quadrant
  // (2 bits of x and y) gives the curve's digit and the orientation of the sub-square.
  static constexpr std::uint8_t kDigit[4][4] = {{0, 1, 3, 2}, {0, 3, 1, 2}, {2, 1, 3, 0}, {2, 3, 1, 0}};
  static constexpr std::uint8_t kNext[4][4] = {{1, 0, 2, 0}, {0, 3, 1, 1}, {2, 2, 0, 3}, {3, 1, 3, 2}};
  std::uint64_t d = 0;
  unsigned state = 0;
  for (int level = bits - 1; level >= 0; --level) {
    const unsigned quadrant = (((x >> level) & 1u) << 1) | ((y >> level) & 1u);
    d = (d << 2) | kDigit[state][quadrant];
    state = kNext[state][quadrant];
  }
  return d;
}

namespace {

constexpr int kBits = 16;  // 65536 cells per axis: ample locality, cheap keys

struct Keyed {
  std::uint64_t key;
  Index id;
};

// Grid coordinates of each point on a 2^kBits grid over the bounding box.
template <class KeyFn>
std::vector<Index> sorted_by_key(std::span<const Vec2> points, KeyFn round_of) {
  const std::size_t n = points.size();
  std::vector<Index> out(n);
  if (n == 0) return out;
  double xmin = INFINITY, ymin = INFINITY, xmax = -INFINITY, ymax = -INFINITY;
  for (const Vec2& p : points) {
    xmin = std::min(xmin, p.x()), xmax = std::max(xmax, p.x());
    ymin = std::min(ymin, p.y()), ymax = std::max(ymax, p.y());
  }
  // One scale for both axes keeps the curve's locality isotropic. Computing in long double
  // avoids overflow for coordinates near the double range's ends.
  const long double span = std::max(static_cast<long double>(xmax) - xmin,
                                    static_cast<long double>(ymax) - ymin);
  const long double cells = static_cast<long double>((1u << kBits) - 1);
  const long double scale = span > 0 ? cells / span : 0.0L;
  auto hilbert_of = [&](std::size_t i) {
    const auto gx = static_cast<std::uint32_t>((points[i].x() - static_cast<long double>(xmin)) * scale);
    const auto gy = static_cast<std::uint32_t>((points[i].y() - static_cast<long double>(ymin)) * scale);
    return (static_cast<std::uint64_t>(round_of(i)) << (2 * kBits)) | hilbert_index(gx, gy, kBits);
  };
  if (n < (std::size_t{1} << 24)) {
    // round (4 bits) | Hilbert index (32 bits) | point id (24 bits): one plain integer sort.
    std::vector<std::uint64_t> keys(n);
    for (std::size_t i = 0; i < n; ++i) keys[i] = (hilbert_of(i) << 24) | i;
    std::sort(keys.begin(), keys.end());
    for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<Index>(keys[i] & 0xFFFFFFu);
    return out;
  }
  std::vector<Keyed> keyed(n);
  for (std::size_t i = 0; i < n; ++i) keyed[i] = {hilbert_of(i), static_cast<Index>(i)};
  std::sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) {
    return a.key < b.key || (a.key == b.key && a.id < b.id);
  });
  for (std::size_t i = 0; i < n; ++i) out[i] = keyed[i].id;
  return out;
}

}  // namespace

std::vector<Index> hilbert_order(std::span<const Vec2> points) {
  return sorted_by_key(points, [](std::size_t) { return 0u; });
}

std::vector<Index> brio_order(std::span<const Vec2> points) {
  // Round r (0 = first inserted) holds a random sample of about n / 2^(R - r) points; the last
  // round holds half of them. Rounds below 64 points are merged into the first.
  const std::size_t n = points.size();
  int rounds = 0;
  while ((n >> (rounds + 1)) >= 64 && rounds < 15) ++rounds;
  return sorted_by_key(points, [rounds](std::size_t i) {
    std::uint64_t h = (i + 1) * 0x9E3779B97F4A7C15ull;  // splitmix64 finaliser: a fixed hash
    h ^= h >> 30, h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 27, h *= 0x94D049BB133111EBull;
    h ^= h >> 31;
    const int level = std::min(std::countr_zero(h | (1ull << 63)), rounds);  // P(level=k)=2^-(k+1)
    return static_cast<unsigned>(rounds - level);
  });
}

}  // namespace rebay
