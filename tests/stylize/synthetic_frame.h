// A frame built in code, with buffers as the renderer makes them: a Doom-like room (textured
// walls, floor and ceiling, a pillar, a step, an opening to the sky) and entities standing in
// it as sprites, with consistent depth, normals, ids and materials.
#pragma once

#include <cstddef>  // before frame_buffers.h, which uses size_t
#include <vector>

#include "artifacts/frame_buffers.h"

namespace gamecomic::testing {

struct SyntheticEntity {
  double x = 0;  // map units, camera at x = 0 looking along +z
  double z = 300;
  double width = 40;
  double height = 56;
  unsigned char r = 40, g = 160, b = 40;  // main colour of the sprite
};

// The room with the entities given (ids 1, 2, ... in order).
FrameBuffers syntheticFrame(int width, int height, const std::vector<SyntheticEntity>& entities);
// The room with three entities: green (id 1), indigo (id 2) and a brown imp (id 3).
FrameBuffers syntheticFrame(int width, int height);

}  // namespace gamecomic::testing
