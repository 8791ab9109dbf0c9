#include "delaunay/spatial_sort.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstring>

namespace rebay {

namespace {

// State machine over the four orientations of the curve: for each level, the quadrant (one bit of
// x and of y) gives the curve's digit and the orientation of the sub-square.
constexpr std::uint8_t kDigit[4][4] = {{0, 1, 3, 2}, {0, 3, 1, 2}, {2, 1, 3, 0}, {2, 3, 1, 0}};
constexpr std::uint8_t kNext[4][4] = {{1, 0, 2, 0}, {0, 3, 1, 1}, {2, 2, 0, 3}, {3, 1, 3, 2}};

// The same machine two levels at a time: for (state, x bits 2, y bits 2) the 4-bit digit pair in
// the low nibble and the next state in bits 4-5. Half the dependent steps of the one-level loop.
struct TwoLevelTable {
  std::uint8_t entry[4][16] = {};
  constexpr TwoLevelTable() {
    for (unsigned state = 0; state < 4; ++state)
      for (unsigned xy = 0; xy < 16; ++xy) {
        const unsigned x = xy >> 2, y = xy & 3u;  // 2 bits each, high level first
        const unsigned q1 = (((x >> 1) & 1u) << 1) | ((y >> 1) & 1u);
        const unsigned s1 = kNext[state][q1];
        const unsigned q2 = ((x & 1u) << 1) | (y & 1u);
        const unsigned digits = (static_cast<unsigned>(kDigit[state][q1]) << 2) | kDigit[s1][q2];
        entry[state][xy] = static_cast<std::uint8_t>(digits | (static_cast<unsigned>(kNext[s1][q2]) << 4));
      }
  }
};
constexpr TwoLevelTable kTwoLevels;

// Four levels at a time: for (state, x bits 4, y bits 4) the 8-bit digit group and the next state
// (bits 8-9), composed from the two-level table. The index is the same; the dependent chain of
// table look-ups is half as long again.
struct FourLevelTable {
  std::uint16_t entry[4][256] = {};
  constexpr FourLevelTable() {
    for (unsigned state = 0; state < 4; ++state)
      for (unsigned xy = 0; xy < 256; ++xy) {
        const unsigned x = xy >> 4, y = xy & 15u;  // 4 bits each, high level first
        const unsigned e1 = kTwoLevels.entry[state][((x >> 2) << 2) | (y >> 2)];
        const unsigned e2 = kTwoLevels.entry[e1 >> 4][((x & 3u) << 2) | (y & 3u)];
        entry[state][xy] = static_cast<std::uint16_t>(((e1 & 15u) << 4) | (e2 & 15u) | ((e2 >> 4) << 8));
      }
  }
};
constexpr FourLevelTable kFourLevels;

}  // namespace

std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y, int bits) {
  std::uint64_t d = 0;
  unsigned state = 0;
  int level = bits - 1;
  if (bits % 2 == 1) {  // an odd top level alone, then pairs
    const unsigned quadrant = (((x >> level) & 1u) << 1) | ((y >> level) & 1u);
    d = kDigit[state][quadrant];
    state = kNext[state][quadrant];
    --level;
  }
  if ((level + 1) % 4 == 2) {  // a pair, then groups of four
    const unsigned xy = (((x >> (level - 1)) & 3u) << 2) | ((y >> (level - 1)) & 3u);
    const unsigned e = kTwoLevels.entry[state][xy];
    d = (d << 4) | (e & 15u);
    state = e >> 4;
    level -= 2;
  }
  for (; level > 2; level -= 4) {
    const unsigned xy = (((x >> (level - 3)) & 15u) << 4) | ((y >> (level - 3)) & 15u);
    const unsigned e = kFourLevels.entry[state][xy];
    d = (d << 8) | (e & 255u);
    state = e >> 8;
  }
  for (; level > 0; level -= 2) {
    const unsigned xy = (((x >> (level - 1)) & 3u) << 2) | ((y >> (level - 1)) & 3u);
    const unsigned e = kTwoLevels.entry[state][xy];
    d = (d << 4) | (e & 15u);
    state = e >> 4;
  }
  return d;
}

std::uint64_t hilbert_index3(std::uint32_t x, std::uint32_t y, std::uint32_t z, int bits) {
  // Skilling (2004), "Programming the Hilbert curve": axes to the transposed index, then the bits
  // interleaved (x first) into one integer.
  std::uint32_t X[3] = {x, y, z};
  const std::uint32_t top = 1u << (bits - 1);
  for (std::uint32_t q = top; q > 1; q >>= 1) {
    const std::uint32_t p = q - 1;
    for (int i = 0; i < 3; ++i) {
      if (X[i] & q) {
        X[0] ^= p;
      } else {
        const std::uint32_t t = (X[0] ^ X[i]) & p;
        X[0] ^= t, X[i] ^= t;
      }
    }
  }
  X[1] ^= X[0], X[2] ^= X[1];
  std::uint32_t t = 0;
  for (std::uint32_t q = top; q > 1; q >>= 1)
    if (X[2] & q) t ^= q - 1;
  for (std::uint32_t& xi : X) xi ^= t;
  std::uint64_t d = 0;
  for (int level = bits - 1; level >= 0; --level)
    for (int i = 0; i < 3; ++i) d = (d << 1) | ((X[i] >> level) & 1u);
  return d;
}

namespace {

// Bits per axis: in 2D enough for about 64 grid cells per point (at most 16: 65536 cells per axis),
// 12 in 3D, so that round (4 bits) | Hilbert index | point id (24 bits) fits one 64-bit key.
// Fewer bits mean fewer radix-sort passes; points sharing a cell keep their id order.
// `fewer` < 4 takes that many bits off in 2D: the 2D BRIO order uses 3 fewer (one to four cells
// per point: at 1e6 points 24 key bits, two radix passes instead of three; the walks after it
// are 2.5% longer, 1.57 steps against 1.53, measured).
template <int D>
int grid_bits(std::size_t n, int fewer = 0) {
  if constexpr (D == 2) {
    return std::clamp((static_cast<int>(std::bit_width(n)) + 1) / 2 + 3 - fewer, 4, 16);
  } else {
    return 12;
  }
}

// The sort keys live in raw storage (a std::vector<std::uint64_t> of the caller's, or Index words
// lent by delaunay_triangulate, two per key): loads and stores go through memcpy, which compiles
// to one move.
inline std::uint64_t load_key(const std::byte* keys, std::size_t i) {
  std::uint64_t k;
  std::memcpy(&k, keys + 8 * i, 8);
  return k;
}
inline void store_key(std::byte* keys, std::size_t i, std::uint64_t k) { std::memcpy(keys + 8 * i, &k, 8); }

// The counts of all P passes of radix_sort from one read of the keys.
template <int P>
void count_digits(const std::byte* keys, std::size_t n, const int* shift, const std::uint64_t* mask,
                  std::size_t buckets, std::size_t* count) {
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t k = load_key(keys, i);
    for (int pass = 0; pass < P; ++pass) ++count[buckets * pass + ((k >> shift[pass]) & mask[pass])];
  }
}

// Stable LSD radix sort of the n keys at `keys` by their bits [lo_bit, hi_bit), 12 bits per pass or fewer,
// with `tmp` (room for n keys) as the second buffer: keys equal there keep their relative order.
// Returns the buffer that holds the result (keys or tmp).
std::byte* radix_sort(std::byte* keys, std::byte* tmp, std::size_t n, int lo_bit, int hi_bit) {
  // At most 12 bits per pass, the bits spread evenly over the passes (24 bits: 2 x 12, 30: 3 x 10).
  constexpr int kMaxRadix = 12, kMaxPasses = 6;
  constexpr std::size_t kBuckets = std::size_t{1} << kMaxRadix;
  const int passes = std::clamp((hi_bit - lo_bit + kMaxRadix - 1) / kMaxRadix, 0, kMaxPasses);
  const int radix = passes > 0 ? (hi_bit - lo_bit + passes - 1) / passes : 0;
  int shift[kMaxPasses] = {};
  std::uint64_t mask[kMaxPasses] = {};
  for (int pass = 0; pass < passes; ++pass) {
    shift[pass] = lo_bit + radix * pass;
    mask[pass] = (std::uint64_t{1} << std::min(radix, hi_bit - shift[pass])) - 1;
  }
  std::vector<std::size_t> count(kBuckets * kMaxPasses);
  switch (passes) {
    case 1: count_digits<1>(keys, n, shift, mask, kBuckets, count.data()); break;
    case 2: count_digits<2>(keys, n, shift, mask, kBuckets, count.data()); break;
    case 3: count_digits<3>(keys, n, shift, mask, kBuckets, count.data()); break;
    case 4: count_digits<4>(keys, n, shift, mask, kBuckets, count.data()); break;
    case 5: count_digits<5>(keys, n, shift, mask, kBuckets, count.data()); break;
    case 6: count_digits<6>(keys, n, shift, mask, kBuckets, count.data()); break;
    default: return keys;
  }
  for (int pass = 0; pass < passes; ++pass) {
    std::size_t* c = count.data() + kBuckets * static_cast<std::size_t>(pass);
    std::size_t sum = 0;
    for (std::size_t b = 0; b < kBuckets; ++b) {
      const std::size_t here = c[b];
      c[b] = sum;
      sum += here;
    }
    const int sh = shift[pass];
    const std::uint64_t m = mask[pass];
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t k = load_key(keys, i);
      store_key(tmp, c[(k >> sh) & m]++, k);
    }
    std::swap(keys, tmp);
  }
  return keys;
}

struct Keyed {
  std::uint64_t key;
  Index id;
};

// Points sorted by (round_of(i), Hilbert index on a 2^bits grid (grid_bits) over the bounding box), D = 2, 3.
// The keys go to `scratch` if it has room for them (4 words per point), else to a buffer of its own.
template <int D, class KeyFn>
std::vector<Index> sorted_by_key(std::span<const Eigen::Matrix<double, D, 1>> points, KeyFn round_of,
                                 std::span<Index> scratch = {}, int fewer_bits = 0) {
  const std::size_t n = points.size();
  const int bits = grid_bits<D>(n, fewer_bits);
  std::vector<Index> out(n);
  if (n == 0) return out;
  Eigen::Matrix<double, D, 1> lo = points[0], hi = points[0];
  for (const auto& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  // One scale for every axis keeps the curve's locality isotropic. Computing in long double
  // avoids overflow for coordinates near the double range's ends.
  long double span = 0;
  for (int d = 0; d < D; ++d) span = std::max(span, static_cast<long double>(hi[d]) - lo[d]);
  const long double cells = static_cast<long double>((1u << bits) - 1);
  const long double scale = span > 0 ? cells / span : 0.0L;
  // 2D: plain double when the span is a normal double (no overflow, no subnormal scale): x87 long
  // double arithmetic is several times slower.
  const bool in_double = D == 2 && span < 0x1p+1000L && span > 0x1p-1000L;
  const double scale_d = static_cast<double>(scale);
  const std::uint32_t max_cell = (1u << bits) - 1;
  auto hilbert_of = [&](std::size_t i) {
    std::uint32_t g[D];
    for (int d = 0; d < D; ++d) {
      g[d] = in_double ? std::min(max_cell, static_cast<std::uint32_t>((points[i][d] - lo[d]) * scale_d))
                       : static_cast<std::uint32_t>((points[i][d] - static_cast<long double>(lo[d])) * scale);
    }
    std::uint64_t h;
    if constexpr (D == 2) {
      h = hilbert_index(g[0], g[1], bits);
    } else {
      h = hilbert_index3(g[0], g[1], g[2], bits);
    }
    return (static_cast<std::uint64_t>(round_of(i)) << (D * bits)) | h;
  };
  if (n < (std::size_t{1} << 24)) {
    // round (4 bits) | Hilbert index (32 or 36 bits) | point id (24 bits): one plain integer sort.
    std::vector<std::uint64_t> own;
    std::byte* keys;
    if (scratch.size() >= 4 * n) {
      keys = reinterpret_cast<std::byte*>(scratch.data());
    } else {
      own.resize(2 * n);
      keys = reinterpret_cast<std::byte*>(own.data());
    }
    for (std::size_t i = 0; i < n; ++i) store_key(keys, i, (hilbert_of(i) << 24) | i);
    // The ids (low 24 bits) are already in order: a stable sort by the bits above them suffices.
    const std::byte* sorted = radix_sort(keys, keys + 8 * n, n, 24, 24 + 4 + D * bits);
    for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<Index>(load_key(sorted, i) & 0xFFFFFFu);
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

// BRIO rounds: round r (0 = first inserted) holds a random sample of about n / 2^(R - r) points;
// the last round holds half of them. Rounds below 64 points are merged into the first.
struct BrioRounds {
  int rounds = 0;
  explicit BrioRounds(std::size_t n) {
    while ((n >> (rounds + 1)) >= 64 && rounds < 15) ++rounds;
  }
  unsigned operator()(std::size_t i) const {
    std::uint64_t h = (i + 1) * 0x9E3779B97F4A7C15ull;  // splitmix64 finaliser: a fixed hash
    h ^= h >> 30, h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 27, h *= 0x94D049BB133111EBull;
    h ^= h >> 31;
    const int level = std::min(std::countr_zero(h | (1ull << 63)), rounds);  // P(level=k)=2^-(k+1)
    return static_cast<unsigned>(rounds - level);
  }
};

}  // namespace

std::vector<Index> hilbert_order(std::span<const Vec2> points) {
  return sorted_by_key<2>(points, [](std::size_t) { return 0u; });
}

std::vector<Index> brio_order(std::span<const Vec2> points) {
  return sorted_by_key<2>(points, BrioRounds(points.size()), {}, 3);
}

std::vector<Index> brio_order(std::span<const Vec2> points, std::span<Index> scratch) {
  return sorted_by_key<2>(points, BrioRounds(points.size()), scratch, 3);
}

std::vector<Index> hilbert_order(std::span<const Vec3> points) {
  return sorted_by_key<3>(points, [](std::size_t) { return 0u; });
}

std::vector<Index> brio_order(std::span<const Vec3> points) {
  return sorted_by_key<3>(points, BrioRounds(points.size()));
}

}  // namespace rebay
