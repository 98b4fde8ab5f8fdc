// The camera's frame and projection (see camera.h).
#include "artifacts/camera.h"

#include <algorithm>
#include <cmath>

#include "core/math.h"

namespace gamecomic {

namespace {

double clampedPitch(double pitch) { return std::clamp(pitch, -89.0, 89.0); }

// The eye-space position (GL convention: x right, y up, looking down -z) of a world point.
glm::dvec3 eyeSpace(const Camera& camera, const glm::dvec3& point) {
  const glm::dvec3 d = point - camera.position;
  return {glm::dot(d, camera.right()), glm::dot(d, camera.up()), -glm::dot(d, camera.forward())};
}

// The focal lengths in normalized device units: x narrower by the aspect and the stretch.
glm::dvec2 focalLengths(const Camera& camera, int width, int height) {
  const double focalY = 1.0 / std::tan(radians(camera.verticalFov) / 2.0);
  const double aspect = static_cast<double>(width) / height;
  return {focalY / (aspect * camera.verticalStretch), focalY};
}

}  // namespace

glm::dvec3 Camera::forward() const {
  const double y = radians(yaw), p = radians(clampedPitch(pitch));
  return {std::cos(p) * std::cos(y), std::cos(p) * std::sin(y), std::sin(p)};
}

glm::dvec3 Camera::right() const {
  const double y = radians(yaw);
  return {std::sin(y), -std::cos(y), 0.0};
}

glm::dvec3 Camera::up() const { return glm::cross(right(), forward()); }

Camera firstPersonCamera(const glm::dvec3& feet, double angle, double eyeHeight) {
  Camera camera;
  camera.position = feet + glm::dvec3(0, 0, eyeHeight);
  camera.yaw = angle;
  return camera;
}

Camera lookAt(const glm::dvec3& eye, const glm::dvec3& target, double verticalFov) {
  Camera camera;
  camera.position = eye;
  camera.verticalFov = verticalFov;
  const glm::dvec3 d = target - eye;
  const double horizontal = std::hypot(d.x, d.y);
  camera.yaw = horizontal > 0 ? degrees(std::atan2(d.y, d.x)) : 0.0;
  if (camera.yaw < 0) camera.yaw += 360.0;
  camera.pitch = clampedPitch(degrees(std::atan2(d.z, horizontal)));
  return camera;
}

std::optional<PixelPoint> projectToPixel(const Camera& camera, int width, int height,
                                         const glm::dvec3& point) {
  const glm::dvec3 eye = eyeSpace(camera, point);
  if (-eye.z < kNearPlane) return std::nullopt;
  const glm::dvec2 focal = focalLengths(camera, width, height);
  const double ndcX = focal.x * eye.x / -eye.z;
  const double ndcY = focal.y * eye.y / -eye.z;
  PixelPoint pixel;
  pixel.x = (ndcX + 1.0) / 2.0 * width;
  pixel.y = (1.0 - ndcY) / 2.0 * height;
  pixel.depth = -eye.z;
  return pixel;
}

glm::dvec3 directionThroughPixel(const Camera& camera, int width, int height, double x, double y) {
  const glm::dvec2 focal = focalLengths(camera, width, height);
  const double ndcX = 2.0 * x / width - 1.0, ndcY = 1.0 - 2.0 * y / height;
  return glm::normalize(camera.forward() + camera.right() * (ndcX / focal.x) +
                        camera.up() * (ndcY / focal.y));
}

glm::mat4 viewProjection(const Camera& camera, int width, int height, bool flipY) {
  const glm::dvec3 r = camera.right(), u = camera.up(), f = camera.forward();
  // Rows of the view rotation are right, up and -forward; columns are written here.
  glm::dmat4 view(1.0);
  view[0] = glm::dvec4(r.x, u.x, -f.x, 0);
  view[1] = glm::dvec4(r.y, u.y, -f.y, 0);
  view[2] = glm::dvec4(r.z, u.z, -f.z, 0);
  glm::dmat4 translate(1.0);
  translate[3] = glm::dvec4(-camera.position, 1.0);

  const glm::dvec2 focal = focalLengths(camera, width, height);
  const double n = kNearPlane, fa = kFarPlane;
  glm::dmat4 projection(0.0);
  projection[0][0] = focal.x;
  projection[1][1] = flipY ? -focal.y : focal.y;
  projection[2][2] = -(fa + n) / (fa - n);
  projection[2][3] = -1.0;
  projection[3][2] = -2.0 * fa * n / (fa - n);
  return glm::mat4(projection * view * translate);
}

}  // namespace gamecomic
