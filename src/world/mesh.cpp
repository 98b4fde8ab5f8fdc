// Walls from sidedefs with Doom's pegging rules; floors and ceilings from GLU's tessellator.
#include "world/mesh.h"

#include <GL/glu.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <tuple>

namespace gamecomic::world {

namespace {

struct Triangle {
  MeshVertex corner[3];
  int sector = kNoIndex;
  int linedef = kNoIndex;
  WallPart part = WallPart::kNone;
};

struct BatchKey {
  Material material;
  int texture;
  int light;
  bool masked;
  auto operator<=>(const BatchKey&) const = default;
};

class MeshBuilder {
 public:
  void add(const BatchKey& key, const Triangle& triangle) { buckets_[key].push_back(triangle); }

  Mesh finish() {
    Mesh mesh;
    for (const auto& [key, triangles] : buckets_) {
      MeshBatch batch;
      batch.texture = key.texture;
      batch.material = key.material;
      batch.light = key.light;
      batch.masked = key.masked;
      batch.firstIndex = static_cast<uint32_t>(mesh.indices.size());
      for (const Triangle& t : triangles) {
        for (const MeshVertex& v : t.corner) {
          mesh.indices.push_back(static_cast<uint32_t>(mesh.vertices.size()));
          mesh.vertices.push_back(v);
        }
        mesh.triangleSector.push_back(t.sector);
        mesh.triangleLinedef.push_back(t.linedef);
        mesh.trianglePart.push_back(t.part);
      }
      batch.indexCount = static_cast<uint32_t>(mesh.indices.size()) - batch.firstIndex;
      mesh.batches.push_back(batch);
    }
    return mesh;
  }

 private:
  std::map<BatchKey, std::vector<Triangle>> buckets_;
};

MeshVertex vertex(double x, double y, double z, double u, double v, const float normal[3]) {
  MeshVertex out;
  out.position[0] = static_cast<float>(x);
  out.position[1] = static_cast<float>(y);
  out.position[2] = static_cast<float>(z);
  out.uv[0] = static_cast<float>(u);
  out.uv[1] = static_cast<float>(v);
  for (int i = 0; i < 3; ++i) out.normal[i] = normal[i];
  return out;
}

// One wall quad seen from its side: a on the viewer's left, b on the right, from z bottom to
// top; textureTop is the z of texel row 0 (before the sidedef's y offset).
struct WallQuad {
  Vertex a, b;
  double bottom = 0, top = 0;
  double textureTop = 0;
  double uStart = 0;  // texels at a
  double vOffset = 0;
};

void addWall(MeshBuilder& out, const BatchKey& key, const WallQuad& q, int sector, int linedef,
             WallPart part) {
  if (q.top - q.bottom <= 0) return;
  const double dx = q.b.x - q.a.x, dy = q.b.y - q.a.y;
  const double length = std::hypot(dx, dy);
  if (length <= 0) return;
  const float normal[3] = {static_cast<float>(dy / length), static_cast<float>(-dx / length), 0};
  const double u0 = q.uStart, u1 = q.uStart + length;
  const auto v = [&](double z) { return q.textureTop - z + q.vOffset; };
  const MeshVertex a0 = vertex(q.a.x, q.a.y, q.bottom, u0, v(q.bottom), normal);
  const MeshVertex b0 = vertex(q.b.x, q.b.y, q.bottom, u1, v(q.bottom), normal);
  const MeshVertex b1 = vertex(q.b.x, q.b.y, q.top, u1, v(q.top), normal);
  const MeshVertex a1 = vertex(q.a.x, q.a.y, q.top, u0, v(q.top), normal);
  out.add(key, {{a0, b0, b1}, sector, linedef, part});
  out.add(key, {{a0, b1, a1}, sector, linedef, part});
}

int wallLight(const Sector& sector, const Vertex& v1, const Vertex& v2) {
  int light = sector.light;
  if (v1.y == v2.y)
    light -= 16;
  else if (v1.x == v2.x)
    light += 16;
  return std::clamp(light, 0, 255);
}

void addWalls(MeshBuilder& out, const Map& map, const TextureSet& textures) {
  for (size_t li = 0; li < map.linedefs.size(); ++li) {
    const Linedef& line = map.linedefs[li];
    const int lineIndex = static_cast<int>(li);
    for (int sideIndex = 0; sideIndex < 2; ++sideIndex) {
      const int sidedef = sideIndex == 0 ? line.front : line.back;
      if (sidedef == kNoIndex) continue;
      const int otherSidedef = sideIndex == 0 ? line.back : line.front;
      const Sidedef& side = map.sidedefs[sidedef];
      const Sector& front = map.sectors[side.sector];
      const Vertex& v1 = map.vertexes[line.v1];
      const Vertex& v2 = map.vertexes[line.v2];
      WallQuad q;
      q.a = sideIndex == 0 ? v1 : v2;
      q.b = sideIndex == 0 ? v2 : v1;
      q.uStart = side.xOffset;
      q.vOffset = side.yOffset;
      const int light = wallLight(front, v1, v2);
      const auto texture = [&](const std::string& name) {
        return name == "-" ? kNoTexture : textures.wall(name);
      };
      const auto height = [&](int id) { return static_cast<double>(textures.textures[id].height); };

      if (otherSidedef == kNoIndex) {
        const int middle = texture(side.middle);
        if (middle == kNoTexture) continue;
        q.bottom = front.floorHeight;
        q.top = front.ceilingHeight;
        q.textureTop = (line.flags & kLineLowerUnpegged) ? front.floorHeight + height(middle)
                                                         : front.ceilingHeight;
        addWall(out, {Material::kWall, middle, light, false}, q, side.sector, lineIndex,
                WallPart::kMiddle);
        continue;
      }

      const Sector& back = map.sectors[map.sidedefs[otherSidedef].sector];
      // Upper wall: where the back ceiling is lower.
      const int upper = texture(side.upper);
      if (upper != kNoTexture && back.ceilingHeight < front.ceilingHeight &&
          !(front.skyCeiling() && back.skyCeiling())) {
        q.bottom = back.ceilingHeight;
        q.top = front.ceilingHeight;
        q.textureTop = (line.flags & kLineUpperUnpegged) ? front.ceilingHeight
                                                         : back.ceilingHeight + height(upper);
        addWall(out, {Material::kWall, upper, light, false}, q, side.sector, lineIndex,
                WallPart::kUpper);
      }
      // Lower wall: where the back floor is higher.
      const int lower = texture(side.lower);
      if (lower != kNoTexture && back.floorHeight > front.floorHeight) {
        q.bottom = front.floorHeight;
        q.top = back.floorHeight;
        q.textureTop = (line.flags & kLineLowerUnpegged) ? front.ceilingHeight : back.floorHeight;
        addWall(out, {Material::kWall, lower, light, false}, q, side.sector, lineIndex,
                WallPart::kLower);
      }
      // Masked middle: drawn once, not tiled vertically, clipped to the opening.
      const int middle = texture(side.middle);
      if (middle != kNoTexture) {
        const double low = std::max(front.floorHeight, back.floorHeight);
        const double high = std::min(front.ceilingHeight, back.ceilingHeight);
        const double top =
            ((line.flags & kLineLowerUnpegged) ? low + height(middle) : high) + side.yOffset;
        q.textureTop = top;
        q.vOffset = 0;
        q.top = std::min(top, high);
        q.bottom = std::max(top - height(middle), low);
        const bool masked = textures.textures[middle].hasTransparency;
        addWall(out, {Material::kWall, middle, light, masked}, q, side.sector, lineIndex,
                WallPart::kMaskedMiddle);
      }
    }
  }
}

// Closed loops of vertex indexes from a sector's boundary edges. With the odd winding rule
// any split of the edges into cycles gives the same region; an open chain (a broken map) is
// closed by a straight edge.
std::vector<std::vector<int>> boundaryLoops(const std::vector<std::pair<int, int>>& edges) {
  std::map<int, std::vector<int>> edgesAt;  // vertex -> edge indexes
  for (size_t e = 0; e < edges.size(); ++e) {
    edgesAt[edges[e].first].push_back(static_cast<int>(e));
    edgesAt[edges[e].second].push_back(static_cast<int>(e));
  }
  std::vector<bool> used(edges.size(), false);
  std::vector<std::vector<int>> loops;
  for (size_t start = 0; start < edges.size(); ++start) {
    if (used[start]) continue;
    used[start] = true;
    std::vector<int> loop = {edges[start].first, edges[start].second};
    int at = edges[start].second;
    while (at != loop.front()) {
      int next = -1;
      for (int e : edgesAt[at])
        if (!used[e]) {
          next = e;
          break;
        }
      if (next < 0) break;  // open chain
      used[next] = true;
      at = edges[next].first == at ? edges[next].second : edges[next].first;
      loop.push_back(at);
    }
    if (loop.back() == loop.front()) loop.pop_back();
    if (loop.size() >= 3) loops.push_back(std::move(loop));
  }
  return loops;
}

struct Tessellation {
  std::deque<std::array<double, 3>> points;  // stable addresses for GLU
  std::vector<std::array<double, 2>> triangleCorners;
  bool failed = false;
};

void GLAPIENTRY onVertex(void* vertexData, void* polygonData) {
  const auto* p = static_cast<const double*>(vertexData);
  static_cast<Tessellation*>(polygonData)->triangleCorners.push_back({p[0], p[1]});
}
void GLAPIENTRY onEdgeFlag(GLboolean, void*) {}  // its presence makes GLU emit plain triangles
void GLAPIENTRY onCombine(GLdouble coords[3], void* [4], GLfloat[4], void** out,
                          void* polygonData) {
  auto* t = static_cast<Tessellation*>(polygonData);
  t->points.push_back({coords[0], coords[1], coords[2]});
  *out = t->points.back().data();
}
void GLAPIENTRY onError(GLenum, void* polygonData) {
  static_cast<Tessellation*>(polygonData)->failed = true;
}
void GLAPIENTRY onBegin(GLenum, void*) {}
void GLAPIENTRY onEnd(void*) {}

class Tessellator {
 public:
  Tessellator() : tess_(gluNewTess()) {
    gluTessProperty(tess_, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    gluTessNormal(tess_, 0, 0, 1);
    gluTessCallback(tess_, GLU_TESS_BEGIN_DATA, reinterpret_cast<_GLUfuncptr>(onBegin));
    gluTessCallback(tess_, GLU_TESS_VERTEX_DATA, reinterpret_cast<_GLUfuncptr>(onVertex));
    gluTessCallback(tess_, GLU_TESS_EDGE_FLAG_DATA, reinterpret_cast<_GLUfuncptr>(onEdgeFlag));
    gluTessCallback(tess_, GLU_TESS_COMBINE_DATA, reinterpret_cast<_GLUfuncptr>(onCombine));
    gluTessCallback(tess_, GLU_TESS_ERROR_DATA, reinterpret_cast<_GLUfuncptr>(onError));
    gluTessCallback(tess_, GLU_TESS_END_DATA, reinterpret_cast<_GLUfuncptr>(onEnd));
  }
  ~Tessellator() { gluDeleteTess(tess_); }
  Tessellator(const Tessellator&) = delete;
  Tessellator& operator=(const Tessellator&) = delete;

  // Triangles (corner triples, counter-clockwise seen from above) covering the loops.
  std::vector<std::array<double, 2>> triangulate(const Map& map,
                                                 const std::vector<std::vector<int>>& loops) {
    Tessellation t;
    gluTessBeginPolygon(tess_, &t);
    for (const auto& loop : loops) {
      gluTessBeginContour(tess_);
      for (int v : loop) {
        t.points.push_back({map.vertexes[v].x, map.vertexes[v].y, 0});
        gluTessVertex(tess_, t.points.back().data(), t.points.back().data());
      }
      gluTessEndContour(tess_);
    }
    gluTessEndPolygon(tess_);
    if (t.failed || t.triangleCorners.size() % 3 != 0) return {};
    auto& c = t.triangleCorners;
    for (size_t i = 0; i < c.size(); i += 3) {
      const double cross = (c[i + 1][0] - c[i][0]) * (c[i + 2][1] - c[i][1]) -
                           (c[i + 1][1] - c[i][1]) * (c[i + 2][0] - c[i][0]);
      if (cross < 0) std::swap(c[i + 1], c[i + 2]);
    }
    return std::move(c);
  }

 private:
  GLUtesselator* tess_;
};

void addFlats(MeshBuilder& out, const Map& map, const TextureSet& textures) {
  std::vector<std::vector<std::pair<int, int>>> edgesOf(map.sectors.size());
  for (const Linedef& line : map.linedefs) {
    const int front = map.frontSector(line), back = map.backSector(line);
    if (front == back) continue;  // both sides in one sector: not a boundary
    if (front != kNoIndex) edgesOf[front].push_back({line.v1, line.v2});
    if (back != kNoIndex) edgesOf[back].push_back({line.v1, line.v2});
  }
  Tessellator tessellator;
  const float up[3] = {0, 0, 1}, down[3] = {0, 0, -1};
  for (size_t s = 0; s < map.sectors.size(); ++s) {
    const Sector& sector = map.sectors[s];
    const auto corners = tessellator.triangulate(map, boundaryLoops(edgesOf[s]));
    const int sectorIndex = static_cast<int>(s);
    const bool skyFloor = sector.floorFlat == "F_SKY1", skyCeiling = sector.skyCeiling();
    const BatchKey floorKey{skyFloor ? Material::kSky : Material::kFloor,
                            skyFloor ? textures.skyTexture : textures.flat(sector.floorFlat),
                            sector.light, false};
    const BatchKey ceilingKey{skyCeiling ? Material::kSky : Material::kCeiling,
                              skyCeiling ? textures.skyTexture : textures.flat(sector.ceilingFlat),
                              sector.light, false};
    for (size_t i = 0; i + 2 < corners.size(); i += 3) {
      Triangle floor, ceiling;
      for (int k = 0; k < 3; ++k) {
        const auto& p = corners[i + k];
        floor.corner[k] = vertex(p[0], p[1], sector.floorHeight, p[0], -p[1], up);
        ceiling.corner[2 - k] = vertex(p[0], p[1], sector.ceilingHeight, p[0], -p[1], down);
      }
      floor.sector = ceiling.sector = sectorIndex;
      out.add(floorKey, floor);
      out.add(ceilingKey, ceiling);
    }
  }
}

}  // namespace

Mesh buildMesh(const Map& map, const TextureSet& textures) {
  MeshBuilder builder;
  addWalls(builder, map, textures);
  addFlats(builder, map, textures);
  return builder.finish();
}

std::vector<double> floorAreaBySector(const Mesh& mesh, size_t sectorCount) {
  std::vector<double> area(sectorCount, 0);
  for (size_t t = 0; t < mesh.triangleSector.size(); ++t) {
    const int sector = mesh.triangleSector[t];
    if (mesh.trianglePart[t] != WallPart::kNone || sector < 0 ||
        static_cast<size_t>(sector) >= sectorCount)
      continue;
    const MeshVertex* v[3];
    for (int k = 0; k < 3; ++k) v[k] = &mesh.vertices[mesh.indices[t * 3 + k]];
    if (v[0]->normal[2] <= 0) continue;  // a ceiling
    area[sector] += 0.5 * std::abs((double(v[1]->position[0]) - v[0]->position[0]) *
                                       (double(v[2]->position[1]) - v[0]->position[1]) -
                                   (double(v[1]->position[1]) - v[0]->position[1]) *
                                       (double(v[2]->position[0]) - v[0]->position[0]));
  }
  return area;
}

}  // namespace gamecomic::world
