// The renderer's test scene (see test_scene.h).
#include "render/test_scene.h"

#include <cmath>

namespace gamecomic::render::testing {

namespace {

constexpr int kHueColors[8][3] = {
    {200, 200, 200}, {170, 110, 60},  {90, 110, 170}, {80, 170, 80},
    {200, 180, 60},  {110, 190, 250}, {230, 60, 60},  {200, 70, 220},
};

IndexedPicture checkerPicture(int width, int height, int hue, int cell) {
  IndexedPicture picture;
  picture.width = width;
  picture.height = height;
  picture.index.resize(static_cast<size_t>(width) * height);
  picture.opaque.assign(picture.index.size(), 1);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const bool dark = ((x / cell) + (y / cell)) % 2 == 1;
      picture.index[static_cast<size_t>(y) * width + x] =
          static_cast<uint8_t>(paletteIndex(hue, dark ? 6 : 0));
    }
  }
  return picture;
}

// A sprite 32 wide and 56 tall with a transparent frame two texels wide and its hot spot at
// the bottom middle, so that it stands on its feet.
IndexedPicture spritePicture(int rotation) {
  IndexedPicture picture;
  picture.width = 32;
  picture.height = 56;
  picture.leftOffset = 16;
  picture.topOffset = 56;
  picture.index.resize(32 * 56);
  picture.opaque.resize(32 * 56);
  for (int y = 0; y < 56; ++y) {
    for (int x = 0; x < 32; ++x) {
      const size_t i = static_cast<size_t>(y) * 32 + x;
      const bool inside = x >= 2 && x < 30 && y >= 2 && y < 54;
      picture.opaque[i] = inside ? 1 : 0;
      // The left half one shade darker, so mirroring is visible.
      const int shade = rotation * 2 + (x < 16 ? 1 : 0);
      picture.index[i] = static_cast<uint8_t>(paletteIndex(kSpriteHue0 + rotation % 2, shade));
    }
  }
  return picture;
}

void addQuad(RenderScene& scene, int picture, Material material, int light,
             const glm::vec3 corners[4], const glm::vec2 texels[4], const glm::vec3& normal) {
  SceneSurface surface;
  surface.picture = picture;
  surface.material = material;
  surface.light = light;
  surface.firstIndex = static_cast<uint32_t>(scene.indices.size());
  const auto base = static_cast<uint32_t>(scene.vertices.size());
  for (int i = 0; i < 4; ++i) scene.vertices.push_back({corners[i], texels[i], normal});
  for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) scene.indices.push_back(base + i);
  surface.indexCount = 6;
  scene.surfaces.push_back(surface);
}

}  // namespace

RenderScene roomScene(int light) {
  RenderScene scene;
  for (int hue = 0; hue < 8; ++hue) {
    for (int shade = 0; shade < kShades; ++shade) {
      const double factor = 1.0 - shade / 32.0;
      for (int c = 0; c < 3; ++c) {
        scene.palette[static_cast<size_t>(paletteIndex(hue, shade)) * 3 + c] =
            static_cast<uint8_t>(std::lround(kHueColors[hue][c] * factor));
      }
    }
  }
  scene.colormap.resize(34 * 256);
  for (int level = 0; level < 34; ++level) {
    for (int i = 0; i < 256; ++i) {
      const int hue = i / kShades, shade = i % kShades;
      const int darker = level < 32 ? std::min(kShades - 1, shade + level) : kShades - 1;
      scene.colormap[static_cast<size_t>(level) * 256 + i] =
          static_cast<uint8_t>(paletteIndex(hue, darker));
    }
  }

  scene.pictures.push_back(checkerPicture(64, 64, kFloorHue, 32));      // 0 floor
  scene.pictures.push_back(checkerPicture(64, 64, kCeilingHue, 32));    // 1 ceiling
  scene.pictures.push_back(checkerPicture(64, 128, kWallHue, 16));      // 2 side walls
  scene.pictures.push_back(checkerPicture(128, 128, kFarWallHue, 64));  // 3 end walls
  IndexedPicture sky = checkerPicture(256, 128, kSkyHue, 64);
  scene.pictures.push_back(sky);  // 4 sky

  const float l = kRoomLength, w = kRoomWidth, h = kRoomHeight;
  const float skyStart = l - 128;
  {  // floor
    const glm::vec3 c[4] = {{0, 0, 0}, {l, 0, 0}, {l, w, 0}, {0, w, 0}};
    const glm::vec2 t[4] = {{0, 0}, {l, 0}, {l, -w}, {0, -w}};
    addQuad(scene, 0, Material::kFloor, light, c, t, {0, 0, 1});
  }
  {  // ceiling, then the sky over the far end
    const glm::vec3 c[4] = {{0, 0, h}, {skyStart, 0, h}, {skyStart, w, h}, {0, w, h}};
    const glm::vec2 t[4] = {{0, 0}, {skyStart, 0}, {skyStart, -w}, {0, -w}};
    addQuad(scene, 1, Material::kCeiling, light, c, t, {0, 0, -1});
    const glm::vec3 s[4] = {{skyStart, 0, h}, {l, 0, h}, {l, w, h}, {skyStart, w, h}};
    addQuad(scene, 4, Material::kSky, light, s, t, {0, 0, -1});
  }
  {  // the walls along x (south and north), then the end walls (west and east)
    const glm::vec3 south[4] = {{0, 0, h}, {l, 0, h}, {l, 0, 0}, {0, 0, 0}};
    const glm::vec3 north[4] = {{l, w, h}, {0, w, h}, {0, w, 0}, {l, w, 0}};
    const glm::vec2 along[4] = {{0, 0}, {l, 0}, {l, h}, {0, h}};
    addQuad(scene, 2, Material::kWall, light, south, along, {0, 1, 0});
    addQuad(scene, 2, Material::kWall, light, north, along, {0, -1, 0});
    const glm::vec3 west[4] = {{0, w, h}, {0, 0, h}, {0, 0, 0}, {0, w, 0}};
    const glm::vec3 east[4] = {{l, 0, h}, {l, w, h}, {l, w, 0}, {l, 0, 0}};
    const glm::vec2 across[4] = {{0, 0}, {w, 0}, {w, h}, {0, h}};
    addQuad(scene, 3, Material::kWall, light, west, across, {1, 0, 0});
    addQuad(scene, 3, Material::kWall, light, east, across, {-1, 0, 0});
  }

  SpriteFrame frame;
  for (int r = 0; r < 8; ++r) {
    scene.spritePictures.push_back(spritePicture(r));
    frame[static_cast<size_t>(r)] = {r, false};
  }
  scene.spriteFrames["TESTA"] = frame;
  // Frame B: Doom's mirrored pairs; rotations 6..8 draw 4..2 mirrored.
  SpriteFrame mirrored = frame;
  for (int r = 5; r < 8; ++r) mirrored[static_cast<size_t>(r)] = {8 - r, true};
  scene.spriteFrames["TESTB"] = mirrored;
  return scene;
}

GlContext& testContext() {
  static GlContext context;
  return context;
}

void paletteColor(const RenderScene& scene, int index, uint8_t rgb[3]) {
  for (int c = 0; c < 3; ++c) rgb[c] = scene.palette[static_cast<size_t>(index) * 3 + c];
}

}  // namespace gamecomic::render::testing
