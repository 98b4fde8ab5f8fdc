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

#include "render/camera.h"
#include "render/frame_buffers.h"
#include "render/gl_context.h"
#include "render/scene.h"

namespace gamecomic::render {

enum BufferMask : unsigned {
  kColorBuffer = 1u << 0,
  kDepthBuffer = 1u << 1,
  kIdBuffer = 1u << 2,
  kMaterialBuffer = 1u << 3,
  kNormalBuffer = 1u << 4,
  kAllBuffers = 0x1fu,
};

// How colour is anti-aliased. The other buffers always hold one surface per pixel.
enum class Antialiasing : uint8_t {
  kNone,
  // Along the edges of the geometry (where id, material or depth change between neighbours)
  // colour is blended across the edge's direction (FXAA's filter, kept off texture detail so
  // Doom's texels stay crisp). Costs a pass over the picture on the CPU.
  kEdges,
  // 4 samples a pixel, averaged. The best edges, but on llvmpipe about three times the cost
  // of a frame.
  kMultisample,
};

struct FrameRequest {
  int width = 1024;
  int height = 768;
  unsigned buffers = kAllBuffers;  // FrameBuffers vectors of buffers not asked for are left empty
  Antialiasing antialiasing = Antialiasing::kEdges;  // ignored for frames without colour
};

// Doom's player translations: the green ramp of the palette recoloured.
enum class PlayerTranslation : uint8_t { kNone = 0, kIndigo = 1, kBrown = 2, kRed = 3 };
// "green" and "" give kNone; "indigo" or "blue", "brown", "red" theirs. Others: kNone.
PlayerTranslation translationForColor(const std::string& color);

struct SpriteInstance {
  int entity = -1;           // index into Session::entities; the id buffer gets entity + 1
  glm::dvec3 position{0.0};  // its feet, map units
  double angle = 0;          // where it faces, degrees counter-clockwise from east
  std::string sprite;        // four-letter prefix: "PLAY", "TROO"
  char frame = 'A';
  PlayerTranslation translation = PlayerTranslation::kNone;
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
