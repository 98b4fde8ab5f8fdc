// The 2½D data of one rendered frame (paper §7): colour plus what the paper lacked, depth,
// entity ids, materials and normals, pixel-aligned. Plain data, so stylization and lettering
// need no GL.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gamecomic {

enum class Material : uint8_t {
  kNone = 0,
  kWall = 1,
  kFloor = 2,
  kCeiling = 3,
  kSky = 4,
  kSprite = 5
};

// Every buffer is row-major with row 0 at the top of the picture, width * height pixels.
struct FrameBuffers {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> color;     // RGBA8, anti-aliased
  std::vector<float> depth;       // distance along the view axis in map units; 0 where nothing
  std::vector<uint32_t> ids;      // entity index + 1 (Session::entities), 0 for the world
  std::vector<uint8_t> material;  // Material
  std::vector<float> normals;     // world-space unit normal, 3 floats a pixel

  size_t pixelCount() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
};

}  // namespace gamecomic
