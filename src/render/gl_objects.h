// The renderer's OpenGL objects that need no state of its own: the vertex layout its buffers
// share, shader programs, view-frustum culling and the texels of an indexed picture.
#pragma once

#include <epoxy/gl.h>

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <initializer_list>
#include <vector>

#include "render/scene.h"

namespace gamecomic::render {

// The vertex layout on the GPU, shared by the map's mesh and the sprites of each frame.
struct GpuVertex {
  float position[3];
  float texel[2];
  float normal[3];
  uint16_t rect[4];  // atlas x, y, width, height
  uint8_t info[4];   // light level, material, flags, translation
  uint32_t entity;   // entity index + 1
};
static_assert(sizeof(GpuVertex) == 48);

// Points the bound vertex array's attributes 0..5 at GpuVertex's fields.
void setVertexLayout();

// Compiles and links a program of the concatenated sources; throws std::runtime_error with the
// driver's log when they do not compile or link.
GLuint linkProgram(std::initializer_list<const char*> vertexSources,
                   std::initializer_list<const char*> fragmentSources);

// The six planes (a, b, c, d: inside where a x + b y + c z + d >= 0) of a view frustum.
std::array<glm::vec4, 6> frustumPlanes(const glm::mat4& m);
// Whether any of the axis-aligned box lo..hi may be inside the planes.
bool boxInFrustum(const std::array<glm::vec4, 6>& planes, const glm::vec3& lo, const glm::vec3& hi);

// The interleaved index-and-opacity texels of a picture (RG8UI).
std::vector<uint8_t> pictureTexels(const IndexedPicture& picture);
// Throws std::invalid_argument when the picture's size and its pixels disagree.
void checkPicture(const IndexedPicture& picture, const char* what);

}  // namespace gamecomic::render
