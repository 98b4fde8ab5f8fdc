// Boxes for bodies, sky and floor for the rest (see synthetic_views.h).
#include "support/synthetic_views.h"

#include <algorithm>
#include <cmath>

namespace gamecomic::testing {
namespace {

constexpr double kBodyRadius = 16;
constexpr double kBodyHeight = 56;
constexpr float kFloorDepth = 4096;

// A colour of its own for each entity, far from the sky's and the floor's.
void entityColor(int entity, uint8_t* rgba) {
  const unsigned hash = static_cast<unsigned>(entity) * 2654435761u;
  rgba[0] = static_cast<uint8_t>(200 + (hash >> 8) % 56);
  rgba[1] = static_cast<uint8_t>((hash >> 16) % 160);
  rgba[2] = static_cast<uint8_t>((hash >> 24) % 160);
  rgba[3] = 255;
}

}  // namespace

SyntheticViews::SyntheticViews(const Session& session) : session_(session), replay_(session) {}

void SyntheticViews::renderInto(const Camera& camera, int tick, int hiddenEntity,
                                const FrameRequest& request, FrameBuffers& out) {
  calls_.push_back({tick, hiddenEntity, request.width, request.height, request.buffers, camera});
  const int width = request.width, height = request.height;
  out.width = width;
  out.height = height;
  const size_t pixels = out.pixelCount();
  std::vector<uint8_t> color(pixels * 4);
  std::vector<float> depth(pixels, kFloorDepth);
  std::vector<uint32_t> ids(pixels, 0);
  std::vector<uint8_t> material(pixels);
  std::vector<float> normals(pixels * 3, 0.0f);
  // The horizon: where a point far ahead at the camera's height lands.
  const auto horizon = projectToPixel(
      camera, width, height,
      camera.position + camera.forward() * 1e4 - glm::dvec3(0, 0, camera.forward().z * 1e4));
  const double horizonY = horizon ? horizon->y : height / 2.0;
  for (int y = 0; y < height; ++y) {
    const bool sky = y < horizonY;
    for (int x = 0; x < width; ++x) {
      const size_t i = static_cast<size_t>(y) * width + x;
      uint8_t* rgba = &color[i * 4];
      rgba[0] = sky ? 110 : 96;
      rgba[1] = sky ? 150 : 80;
      rgba[2] = sky ? 210 : 60;
      rgba[3] = 255;
      material[i] = static_cast<uint8_t>(sky ? Material::kSky : Material::kFloor);
      if (sky) depth[i] = 0;
      normals[i * 3 + 2] = 1;
    }
  }

  replay_.stateAt(tick, state_);
  for (size_t e = 0; e < state_.size(); ++e) {
    const EntityState& s = state_[e];
    if (!s.present || static_cast<int>(e) == hiddenEntity) continue;
    double left = width, right = -1, top = height, bottom = -1, nearest = 1e18;
    bool behind = false;
    for (double dx : {-kBodyRadius, kBodyRadius}) {
      for (double dy : {-kBodyRadius, kBodyRadius}) {
        for (double dz : {0.0, kBodyHeight}) {
          const auto p = projectToPixel(camera, width, height, {s.x + dx, s.y + dy, s.z + dz});
          if (!p) {
            behind = true;
            continue;
          }
          left = std::min(left, p->x);
          right = std::max(right, p->x);
          top = std::min(top, p->y);
          bottom = std::max(bottom, p->y);
          nearest = std::min(nearest, p->depth);
        }
      }
    }
    if (behind) continue;
    const int x0 = std::max(0, static_cast<int>(std::floor(left)));
    const int x1 = std::min(width - 1, static_cast<int>(std::floor(right)));
    const int y0 = std::max(0, static_cast<int>(std::floor(top)));
    const int y1 = std::min(height - 1, static_cast<int>(std::floor(bottom)));
    uint8_t rgba[4];
    entityColor(static_cast<int>(e), rgba);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const size_t i = static_cast<size_t>(y) * width + x;
        if (depth[i] != 0 && depth[i] <= nearest) continue;
        depth[i] = static_cast<float>(nearest);
        ids[i] = static_cast<uint32_t>(e) + 1;
        material[i] = static_cast<uint8_t>(Material::kSprite);
        std::copy(rgba, rgba + 4, &color[i * 4]);
      }
    }
  }
  out.color = request.buffers & kColorBuffer ? std::move(color) : std::vector<uint8_t>();
  out.depth = request.buffers & kDepthBuffer ? std::move(depth) : std::vector<float>();
  out.ids = request.buffers & kIdBuffer ? std::move(ids) : std::vector<uint32_t>();
  out.material = request.buffers & kMaterialBuffer ? std::move(material) : std::vector<uint8_t>();
  out.normals = request.buffers & kNormalBuffer ? std::move(normals) : std::vector<float>();
}

}  // namespace gamecomic::testing
