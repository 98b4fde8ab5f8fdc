// Angles and headings as the simulator keeps them: degrees, 0 = east, counter-clockwise,
// normalized to [0, 360).
#pragma once

#include <cmath>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/math.h"

namespace gamecomic::sim {

// The signed difference b - a in degrees, in (-180, 180].
inline double angleDelta(double a, double b) {
  double d = std::fmod(b - a, 360.0);
  if (d <= -180) d += 360;
  if (d > 180) d -= 360;
  return d;
}
inline double normalized(double angle) {
  angle = std::fmod(angle, 360.0);
  return angle < 0 ? angle + 360 : angle;
}
inline double headingTo(glm::dvec2 from, glm::dvec2 to) {
  return normalized(degrees(std::atan2(to.y - from.y, to.x - from.x)));
}
inline glm::dvec2 flat(glm::dvec3 v) { return {v.x, v.y}; }

}  // namespace gamecomic::sim
