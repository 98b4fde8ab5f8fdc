// A ray-cast room for stylization and lettering tests and the benchmark.
#include "stylize/synthetic_frame.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace gamecomic::testing {
namespace {

constexpr double kFloor = -41;  // eye height 41, as Doom's
constexpr double kCeiling = 87;
constexpr double kLeftWall = -180;
constexpr double kRightWall = 240;
constexpr double kBackWall = 900;
constexpr double kStepZ = 620;  // the floor rises by kStepHeight from here on
constexpr double kStepHeight = 16;
constexpr double kPillarX0 = 60, kPillarX1 = 110, kPillarZ0 = 330, kPillarZ1 = 380;

double hashNoise(int x, int y, int salt) {
  uint32_t h = static_cast<uint32_t>(x) * 374761393u + static_cast<uint32_t>(y) * 668265263u +
               static_cast<uint32_t>(salt) * 2246822519u;
  h = (h ^ (h >> 13)) * 1274126177u;
  h ^= h >> 16;
  return (h & 0xffffff) / static_cast<double>(0xffffff);
}

double valueNoise(double x, double y, int salt) {
  const int ix = static_cast<int>(std::floor(x));
  const int iy = static_cast<int>(std::floor(y));
  const double fx = x - ix, fy = y - iy;
  const double a = hashNoise(ix, iy, salt), b = hashNoise(ix + 1, iy, salt);
  const double c = hashNoise(ix, iy + 1, salt), d = hashNoise(ix + 1, iy + 1, salt);
  return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy;
}

// Texture-like grain: blotches plus per-texel speckle, as Doom's textures have.
double grain(double u, double v, int salt) {
  return 0.55 * valueNoise(u / 24, v / 24, salt) + 0.25 * valueNoise(u / 6, v / 6, salt + 1) +
         0.2 *
             hashNoise(static_cast<int>(std::floor(u)), static_cast<int>(std::floor(v)), salt + 2);
}

struct Hit {
  double t = std::numeric_limits<double>::infinity();
  Material material = Material::kNone;
  double nx = 0, ny = 0, nz = 0;
  double u = 0, v = 0;  // texture coordinates in map units
  uint32_t id = 0;
  double r = 0, g = 0, b = 0;  // sprite colour, before lighting
};

void tryPlane(Hit& hit, double t, Material material, double nx, double ny, double nz, double u,
              double v) {
  if (t > 1e-6 && t < hit.t) {
    hit.t = t;
    hit.material = material;
    hit.nx = nx, hit.ny = ny, hit.nz = nz;
    hit.u = u, hit.v = v;
    hit.id = 0;
  }
}

// The sprite's shape in its own coordinates (0..1 across, 0 at the feet, 1 at the top):
// head, body, arms and legs of a standing figure.
bool spriteCovers(double s, double h, double& shade) {
  const double headX = (s - 0.5) / 0.14, headY = (h - 0.87) / 0.11;
  if (headX * headX + headY * headY <= 1) {
    shade = 1.1;
    return true;
  }
  const double bodyX = (s - 0.5) / 0.3, bodyY = (h - 0.55) / 0.22;
  if (bodyX * bodyX + bodyY * bodyY <= 1) {
    shade = 0.85 + 0.25 * (1 - std::fabs(bodyX));
    return true;
  }
  if (h < 0.38 && h >= 0 && ((s > 0.28 && s < 0.45) || (s > 0.55 && s < 0.72))) {
    shade = 0.7;
    return true;
  }
  if (h > 0.35 && h < 0.7 && ((s > 0.06 && s < 0.2) || (s > 0.8 && s < 0.94))) {
    shade = 0.8;
    return true;
  }
  return false;
}

}  // namespace

FrameBuffers syntheticFrame(int width, int height, const std::vector<SyntheticEntity>& entities) {
  FrameBuffers frame;
  frame.width = width;
  frame.height = height;
  const size_t count = frame.pixelCount();
  frame.color.assign(4 * count, 0);
  frame.depth.assign(count, 0);
  frame.ids.assign(count, 0);
  frame.material.assign(count, 0);
  frame.normals.assign(3 * count, 0);

  const double focal = width / 2.0;  // 90 degrees across
  for (int py = 0; py < height; ++py) {
    for (int px = 0; px < width; ++px) {
      const double dx = (px + 0.5 - width / 2.0) / focal;
      const double dy = -(py + 0.5 - height / 2.0) / focal;
      const double dz = 1.0;
      Hit hit;
      // Floor, raised beyond the step.
      if (dy < 0) {
        double t = kFloor / dy;
        if (t * dz < kStepZ) {
          tryPlane(hit, t, Material::kFloor, 0, 1, 0, t * dx, t * dz);
        } else {
          t = (kFloor + kStepHeight) / dy;
          if (t * dz >= kStepZ) tryPlane(hit, t, Material::kFloor, 0, 1, 0, t * dx, t * dz);
        }
        // The riser of the step.
        const double tr = kStepZ / dz;
        const double yr = tr * dy;
        if (yr >= kFloor && yr <= kFloor + kStepHeight) {
          tryPlane(hit, tr, Material::kWall, 0, 0, -1, tr * dx, yr);
        }
      }
      if (dy > 0) {
        const double t = kCeiling / dy;
        const bool sky = t * dz > 420 && t * dz < 760 && t * dx > -120 && t * dx < 150;
        tryPlane(hit, t, sky ? Material::kSky : Material::kCeiling, 0, -1, 0, t * dx, t * dz);
      }
      if (dx < 0)
        tryPlane(hit, kLeftWall / dx, Material::kWall, 1, 0, 0, kLeftWall / dx * dz,
                 kLeftWall / dx * dy);
      if (dx > 0)
        tryPlane(hit, kRightWall / dx, Material::kWall, -1, 0, 0, kRightWall / dx * dz,
                 kRightWall / dx * dy);
      tryPlane(hit, kBackWall / dz, Material::kWall, 0, 0, -1, kBackWall / dz * dx,
               kBackWall / dz * dy);
      // The pillar: its front face and the side facing the camera axis.
      {
        const double t = kPillarZ0 / dz;
        const double x = t * dx, y = t * dy;
        if (x >= kPillarX0 && x <= kPillarX1 && y >= kFloor && y <= kCeiling) {
          tryPlane(hit, t, Material::kWall, 0, 0, -1, x, y);
        }
        const double ts = kPillarX0 / dx;
        if (dx > 0) {
          const double z = ts * dz, ys = ts * dy;
          if (z >= kPillarZ0 && z <= kPillarZ1 && ys >= kFloor && ys <= kCeiling) {
            tryPlane(hit, ts, Material::kWall, -1, 0, 0, z, ys);
          }
        }
      }
      // Sprites face the camera.
      for (size_t e = 0; e < entities.size(); ++e) {
        const SyntheticEntity& entity = entities[e];
        const double t = entity.z / dz;
        if (t >= hit.t) continue;
        const double s = (t * dx - (entity.x - entity.width / 2)) / entity.width;
        const double feet = kFloor + (entity.z >= kStepZ ? kStepHeight : 0);
        const double h = (t * dy - feet) / entity.height;
        double shade = 1;
        if (s < 0 || s > 1 || h < 0 || h > 1 || !spriteCovers(s, h, shade)) continue;
        const double speckle = 0.8 + 0.4 * grain(s * 40, h * 56, 90 + static_cast<int>(e));
        hit.t = t;
        hit.material = Material::kSprite;
        hit.nx = 0, hit.ny = 0, hit.nz = -1;
        hit.id = static_cast<uint32_t>(e + 1);
        hit.r = entity.r * shade * speckle;
        hit.g = entity.g * shade * speckle;
        hit.b = entity.b * shade * speckle;
      }

      const size_t i = static_cast<size_t>(py) * width + px;
      double r = 0, g = 0, b = 0;
      const double distance = hit.t * dz;
      const double light = std::clamp(1.05 - distance / 1400.0, 0.35, 1.0) * 0.72;
      switch (hit.material) {
        case Material::kWall: {
          // Bricks with mortar, brownish grey.
          const double row = std::floor(hit.v / 16);
          const double shift = std::fmod(row, 2.0) * 16;
          const double bu = std::fmod(std::fabs(hit.u + shift + 4000), 32.0);
          const double bv = std::fmod(std::fabs(hit.v + 4000), 16.0);
          const bool mortar = bu < 2 || bv < 2;
          const double n = grain(hit.u, hit.v, 7);
          const double base = mortar ? 70 : 110 + 70 * n;
          r = base * 1.05, g = base * 0.9, b = base * 0.75;
          break;
        }
        case Material::kFloor: {
          const bool seam = std::fmod(std::fabs(hit.u + 4096), 64.0) < 2 ||
                            std::fmod(std::fabs(hit.v + 4096), 64.0) < 2;
          const double n = grain(hit.u, hit.v, 11);
          const double base = seam ? 40 : 80 + 60 * n;
          r = base * 0.8, g = base * 0.85, b = base * 0.7;
          break;
        }
        case Material::kCeiling: {
          const double n = grain(hit.u, hit.v, 13);
          const double base = 90 + 50 * n;
          r = g = b = base;
          break;
        }
        case Material::kSky: {
          const double n = valueNoise(px / 60.0, py / 30.0, 17);
          r = 120 + 60 * n, g = 150 + 60 * n, b = 220;
          break;
        }
        case Material::kSprite:
          r = hit.r, g = hit.g, b = hit.b;
          break;
        case Material::kNone:
          break;
      }
      const double lit = hit.material == Material::kSky ? 1.0 : light;
      frame.color[4 * i + 0] = static_cast<uint8_t>(std::clamp(r * lit, 0.0, 255.0));
      frame.color[4 * i + 1] = static_cast<uint8_t>(std::clamp(g * lit, 0.0, 255.0));
      frame.color[4 * i + 2] = static_cast<uint8_t>(std::clamp(b * lit, 0.0, 255.0));
      frame.color[4 * i + 3] = 255;
      frame.depth[i] = hit.material == Material::kSky ? 0.0f : static_cast<float>(distance);
      frame.ids[i] = hit.id;
      frame.material[i] = static_cast<uint8_t>(hit.material);
      frame.normals[3 * i + 0] = static_cast<float>(hit.nx);
      frame.normals[3 * i + 1] = static_cast<float>(hit.ny);
      frame.normals[3 * i + 2] = static_cast<float>(hit.nz);
    }
  }
  return frame;
}

FrameBuffers syntheticFrame(int width, int height) {
  return syntheticFrame(width, height,
                        {{-70, 240, 40, 56, 40, 170, 50},
                         {20, 300, 40, 56, 70, 70, 190},
                         {125, 270, 44, 60, 150, 90, 50}});
}

}  // namespace gamecomic::testing
