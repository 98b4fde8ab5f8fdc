// Anti-aliasing of a single-sampled frame along the edges of its geometry, on the CPU.
//
// Where a pixel's id, material or depth differs from a neighbour's (the 2½D buffers tell the
// silhouettes and creases exactly), FXAA's filter (Lottes 2009: the luminance gradient over
// the four diagonal neighbours gives the edge's direction; two and four bilinear taps along it
// are blended, the four-tap blend kept unless it leaves the local luminance range) replaces the
// pixel's colour. Elsewhere the colour is kept, so Doom's crisp texels are not blurred.
#pragma once

#include <cstdint>
#include <vector>

#include "artifacts/frame_buffers.h"

namespace gamecomic::render {

// REQUIRES: frame.color, depth, ids and material are filled. scratch: reused storage.
void antialiasEdges(FrameBuffers& frame, std::vector<uint8_t>& scratch);

// Whether two pixels (indices into the buffers) lie on different surfaces: id, material, or
// a depth jump of more than 3% (and 2 map units).
bool surfacesDiffer(const FrameBuffers& frame, size_t a, size_t b);

}  // namespace gamecomic::render
