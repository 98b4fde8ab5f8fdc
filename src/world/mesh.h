// The 3D geometry of a map as the renderer draws it: wall quads from sidedefs (upper, middle,
// lower, masked middles of two-sided lines) and floor and ceiling polygons of each sector
// tessellated with GLU's tessellator, grouped in batches of one texture, material and light.
//
// Positions are Doom map units (x east, y north, z up). Texture coordinates are in texels of
// the batch's texture: divide by its width and height and repeat, except masked middles,
// whose v stays in [0, height] (Doom does not tile them vertically). Triangles wind
// counter-clockwise seen from the side their normal points to. Sky batches (material kSky,
// texture TextureSet::skyTexture) mark where the sky shows; their uv are flat-like and the
// renderer should look the sky up by view direction instead. The mesh is a function of the
// Map's sector heights: to draw a door open, change the heights in a copy and build again.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "artifacts/frame_buffers.h"
#include "world/map.h"
#include "world/textures.h"

namespace gamecomic::world {

struct MeshVertex {
  float position[3] = {0, 0, 0};
  float uv[2] = {0, 0};  // texels
  float normal[3] = {0, 0, 1};
};

enum class WallPart : uint8_t { kNone, kUpper, kMiddle, kLower, kMaskedMiddle };

struct MeshBatch {
  int texture = kNoTexture;  // TextureSet::textures index
  Material material = Material::kWall;
  // The sector's light level (0..255); walls get Doom's fake contrast (16 darker on lines
  // running east-west, 16 brighter on lines running north-south).
  int light = 160;
  bool masked = false;      // two-sided middle texture with see-through texels: alpha test
  uint32_t firstIndex = 0;  // into Mesh::indices
  uint32_t indexCount = 0;  // a multiple of 3
};

struct Mesh {
  std::vector<MeshVertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<MeshBatch> batches;  // sorted by (material, texture, light)
  // Per triangle (indices.size() / 3): the sector it belongs to (walls: the sidedef's sector)
  // and, for walls, the linedef and part; kNoIndex / kNone for floors and ceilings.
  std::vector<int> triangleSector;
  std::vector<int> triangleLinedef;
  std::vector<WallPart> trianglePart;
};

// Builds the mesh. A wall part whose texture is "-" gets no surface, nor does one of zero
// height (a closed door's inner walls); upper walls between two sky ceilings are left out,
// as in Doom.
Mesh buildMesh(const Map& map, const TextureSet& textures);

// The area of the floor triangles of each sector (for checking the tessellation).
std::vector<double> floorAreaBySector(const Mesh& mesh, size_t sectorCount);

}  // namespace gamecomic::world
