// A camera in Doom's coordinates: map units, z up, angles in degrees counter-clockwise from
// east (Doom's angle convention). The renderer, the camera solver and lettering share the one
// projection below, so a point projected here lands on the pixel the renderer drew it on.
#pragma once

#include <glm/glm.hpp>
#include <optional>

namespace gamecomic {

// Doom's eye height above a player's feet (VIEWHEIGHT).
inline constexpr double kPlayerEyeHeight = 41.0;
// Doom's own field of view: 64 degrees top to bottom (the 200 rows of its 320 x 200 picture),
// 90 degrees across a 4:3 picture once stretched (see Camera::verticalStretch).
inline constexpr double kDoomVerticalFov = 64.010820627834;

struct Camera {
  glm::dvec3 position{0.0};               // the eye, in map units
  double yaw = 0;                         // degrees, counter-clockwise from east
  double pitch = 0;                       // degrees, positive looks up; kept within (-89, 89)
  double verticalFov = kDoomVerticalFov;  // degrees, top to bottom of the picture
  // Doom drew 320x200 pictures on 4:3 screens, so everything looked 1.2 times taller than it
  // is. 1.2 gives the game's look (pixels 1.2 times narrower than tall, in effect: the
  // horizontal field of view is 2 atan(aspect * stretch * tan(verticalFov / 2))), 1 the true
  // proportions.
  double verticalStretch = 1.2;

  glm::dvec3 forward() const;  // unit view direction
  glm::dvec3 right() const;    // unit, horizontal
  glm::dvec3 up() const;       // unit, perpendicular to forward and right
};

// A camera at an entity's eyes looking where it faces, level. feet: the entity's position
// (z at its feet); angle in degrees as in the log.
Camera firstPersonCamera(const glm::dvec3& feet, double angle, double eyeHeight = kPlayerEyeHeight);
// A camera at eye looking at target (yaw and pitch from the direction between them).
Camera lookAt(const glm::dvec3& eye, const glm::dvec3& target,
              double verticalFov = kDoomVerticalFov);

// Where a point of the map appears in a picture of width x height pixels: x to the right and
// y down from the top-left corner of the picture (pixel (i, j) covers [i, i+1) x [j, j+1)),
// depth the distance along the view axis in map units, as in FrameBuffers::depth.
struct PixelPoint {
  double x = 0;
  double y = 0;
  double depth = 0;
};
// nullopt when the point is behind the camera or nearer than its near plane (kNearPlane).
std::optional<PixelPoint> projectToPixel(const Camera& camera, int width, int height,
                                         const glm::dvec3& point);

// The direction (unit, in the map) in which the camera sees the point (x, y) of a picture of
// width x height pixels: the inverse of projectToPixel.
glm::dvec3 directionThroughPixel(const Camera& camera, int width, int height, double x, double y);

inline constexpr double kNearPlane = 2.0;
inline constexpr double kFarPlane = 65536.0;

// World to clip space, as OpenGL takes it (column vectors). flipY renders the picture upside
// down in GL's bottom-up convention, so that reading it back gives row 0 at the top.
glm::mat4 viewProjection(const Camera& camera, int width, int height, bool flipY);

}  // namespace gamecomic
