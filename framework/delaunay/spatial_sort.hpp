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
// The same permutation, with `scratch` (if it has at least 4 words per point; its contents are
// overwritten) in place of the sort's own working memory: delaunay_triangulate lends it the
// triangle arrays before it fills them, so that no extra pages are touched.
std::vector<Index> brio_order(std::span<const Vec2> points, std::span<Index> scratch);

// 3D (the tetrahedral mesher): index of (x, y, z) in [0, 2^bits)^3 along the Hilbert curve
// (Skilling's transform, 3 * bits <= 63), and the same two orders over a 3D point set.
std::uint64_t hilbert_index3(std::uint32_t x, std::uint32_t y, std::uint32_t z, int bits);
std::vector<Index> hilbert_order(std::span<const Vec3> points);
std::vector<Index> brio_order(std::span<const Vec3> points);

}  // namespace rebay
