// The circle's constant and the turns between degrees and radians, in one place: headings and
// fields of view are degrees in every artifact, the trigonometry is in radians.
#pragma once

#include <numbers>

namespace gamecomic {

inline constexpr double kPi = std::numbers::pi;

constexpr double radians(double degrees) { return degrees * kPi / 180.0; }
constexpr double degrees(double radians) { return radians * 180.0 / kPi; }

}  // namespace gamecomic
