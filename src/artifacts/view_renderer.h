// The seam in front of the renderer: what the director and the panels stage ask of one, a
// picture of a session's world at a tick seen from a camera. The GL renderer implements it
// (render/session_views.h); tests implement it with neither GL nor a WAD.
#pragma once

#include <cstdint>
#include <stdexcept>

#include "artifacts/camera.h"
#include "artifacts/frame_buffers.h"

namespace gamecomic {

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
  // Sprites drawn from their pictures magnified this many times (1, 2 or 4) by Scale2x, for
  // frames large enough that a sprite's texel covers several pixels (print pictures): their
  // staircases become diagonals instead of hard blocks. 1 draws the texels as they are.
  int spriteMagnify = 1;
};

// A view that cannot be drawn as asked, whatever the input's fault: more sprites in sight than
// the renderer holds at once, even unmagnified. what() says why ("its 900 sprites do not fit
// …"), for the caller to name the frame.
class ViewTooCrowded : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ViewRenderer {
 public:
  virtual ~ViewRenderer() = default;

  // The world as it stands at tick (doors and lifts where they are then, every entity present
  // then) seen from camera, with hiddenEntity (an index into Session::entities, -1 for none)
  // left out: a first-person view does not show the one it looks out of. Fills the buffers
  // request.buffers names into out, reusing its storage.
  virtual void renderInto(const Camera& camera, int tick, int hiddenEntity,
                          const FrameRequest& request, FrameBuffers& out) = 0;

  FrameBuffers render(const Camera& camera, int tick, int hiddenEntity,
                      const FrameRequest& request) {
    FrameBuffers out;
    renderInto(camera, tick, hiddenEntity, request, out);
    return out;
  }
};

}  // namespace gamecomic
