/// \file types.hpp
/// \brief Basic geometric types and constants. SI units and radians everywhere inside the code.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <numbers>

namespace hf {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;
inline constexpr double kDegToRad = std::numbers::pi / 180.0;

/// Side of a blade section. Back = suction side (faces upstream on a propeller), face = pressure side.
enum class Side { kFace = 0, kBack = 1 };

}  // namespace hf
