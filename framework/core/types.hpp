// Basic types shared by every part of rebay.
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace rebay {

// All mesh indices are 32-bit: flat arrays stay compact and cache-friendly.
using Index = std::int32_t;
inline constexpr Index kNone = -1;

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

}  // namespace rebay
