// Spatially coherent insertion orders: Hilbert-curve order and BRIO (biased randomised insertion
// order, Amenta, Choi and Rote 2003: random rounds of doubling size, each in Hilbert order). With
// BRIO the expected cost of Bowyer-Watson stays O(N log N) even for sorted or clustered input,
// while consecutive points stay close, so each walk is short.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/types.hpp"

namespace rebay {

// Index of (x, y) in [0, 2^bits)^2 along the Hilbert curve.
std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y, int bits);

// The permutation of `points` in Hilbert order over their bounding box.
std::vector<Index> hilbert_order(std::span<const Vec2> points);

// The BRIO permutation: deterministic (the rounds come from a hash of the index).
std::vector<Index> brio_order(std::span<const Vec2> points);

}  // namespace rebay
