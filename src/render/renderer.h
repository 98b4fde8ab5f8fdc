// The renderer: one OpenGL pass draws a map and its sprites into colour, linear depth, entity
// ids, materials and normals (the paper's 2½D data, §7), read back as FrameBuffers.
//
// It draws as Doom does: textures with nearest filtering, each sector's light level darkened
// with distance through COLORMAP (light diminishing, with the game's lighter and darker walls
// along the axes), the sky drawn in screen space around the viewer, things as billboards facing
// the view plane with the rotation frame chosen from the angle they are seen at, transparent
// texels left out. Colour is anti-aliased along geometric edges; the other buffers take one sample
// per pixel, so an id or a depth is always one surface's, never a blend (see Antialiasing).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "artifacts/camera.h"
#include "artifacts/frame_buffers.h"
#include "artifacts/view_renderer.h"
#include "log/player_colors.h"
#include "render/gl_context.h"
#include "render/scene.h"

namespace gamecomic::render {

// A sprite's player translation: the green ramp of the palette recoloured into the player's
// colour (world/player_translation.h); green draws the sprite as it is.
using PlayerTranslation = PlayerColor;
// The translation of a colour of the log ("blue"); green for "" and any word not a colour.
PlayerTranslation translationForColor(const std::string& color);

struct SpriteInstance {
  int entity = -1;           // index into Session::entities; the id buffer gets entity + 1
  glm::dvec3 position{0.0};  // its feet, map units
  double angle = 0;          // where it faces, degrees counter-clockwise from east
  std::string sprite;        // four-letter prefix: "PLAY", "TROO"
  char frame = 'A';
  PlayerTranslation translation = PlayerTranslation::kGreen;
  int light = 160;          // light level of the sector it stands in, 0..255
  bool fullBright = false;  // drawn unlit (muzzle flashes, fireballs)
};

// Doom's rotation (0..7, index into SpriteFrame) of a thing facing `angle` seen from `viewer`.
int spriteRotation(const glm::dvec3& viewer, const glm::dvec3& thing, double angle);

class Renderer {
 public:
  // Uploads the scene's geometry and pictures. REQUIRES: context is current and outlives the
  // renderer; scene outlives the renderer (sprite pictures are uploaded as they are first
  // drawn).
  Renderer(GlContext& context, const RenderScene& scene);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws one frame. Throws std::invalid_argument for a sprite frame the scene lacks or a size
  // outside 1..8192.
  FrameBuffers render(const Camera& camera, std::span<const SpriteInstance> sprites,
                      const FrameRequest& request = {});
  // Same, reusing out's storage.
  void render(const Camera& camera, std::span<const SpriteInstance> sprites,
              const FrameRequest& request, FrameBuffers& out);

  // Whether the scene has this sprite frame ("PLAY", 'A').
  bool hasSpriteFrame(const std::string& sprite, char frame) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gamecomic::render
