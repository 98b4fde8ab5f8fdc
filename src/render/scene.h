// What the renderer draws: a map's geometry and pictures in Doom's palette, as plain data.
//
// A RenderScene is built once per map (render/world_scene.h makes one from a world::World; the
// tests build small ones by hand) and uploaded once by a Renderer. Pictures keep Doom's palette
// indices, so lighting goes through the game's own COLORMAP and players are recoloured with the
// game's own translation, as the game does.
#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <map>
#include <string>
#include <vector>

#include "artifacts/frame_buffers.h"

namespace gamecomic::render {

// A picture in palette indices. Row-major, row 0 at the top.
struct IndexedPicture {
  int width = 0;
  int height = 0;
  // Sprites: the hot spot (patch offsets): the picture's left edge is leftOffset texels left of
  // the thing's position, its top edge topOffset texels above the thing's feet.
  int leftOffset = 0;
  int topOffset = 0;
  std::vector<uint8_t> index;   // palette index per texel
  std::vector<uint8_t> opaque;  // 1 where the picture has a texel, 0 where it is transparent
};

struct SceneVertex {
  glm::vec3 position{0.0f};  // map units
  glm::vec2 texel{0.0f};     // texture coordinates in texels (u right, v down); they repeat
  glm::vec3 normal{0.0f};    // unit, world space
};

// A run of triangles (three indices each) sharing a picture, a material and a light level.
struct SceneSurface {
  int picture = -1;  // index into RenderScene::pictures; for kSky the sky picture
  Material material = Material::kWall;
  // 0..255: the sector's light level, with any fake contrast of walls already added.
  int light = 160;
  bool masked = false;      // a two-sided middle texture: v does not repeat (Doom does not tile it)
  uint32_t firstIndex = 0;  // into RenderScene::indices
  uint32_t indexCount = 0;
};

// One rotation of a sprite frame: the picture and whether it is drawn mirrored.
struct SpriteRotation {
  int picture = -1;  // index into RenderScene::spritePictures; -1 when the WAD lacks it
  bool mirrored = false;
};

// The eight rotations of one frame, Doom's rotations 1..8 at [0..7] (1 shows the thing's front,
// 5 its back; see spriteRotation). A frame drawn the same from every side (rotation 0 in the
// WAD) has the same picture eight times.
using SpriteFrame = std::array<SpriteRotation, 8>;

struct RenderScene {
  std::array<uint8_t, 768> palette{};  // PLAYPAL's first palette, RGB
  std::vector<uint8_t> colormap;       // COLORMAP: 34 maps of 256 indices; 0 brightest, 31 darkest
  std::vector<IndexedPicture> pictures;  // wall textures, flats and skies
  std::vector<SceneVertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<SceneSurface> surfaces;
  std::vector<IndexedPicture> spritePictures;
  std::map<std::string, SpriteFrame> spriteFrames;  // "PLAYA": sprite prefix + frame letter
};

}  // namespace gamecomic::render
