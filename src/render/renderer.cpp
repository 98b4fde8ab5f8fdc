// The OpenGL side of the renderer: uploads, the scene pass, the resolve and the read-back.
#include "render/renderer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <map>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

#include "core/math.h"
#include "render/atlas.h"
#include "render/edge_antialias.h"
#include "render/gl_objects.h"
#include "render/shaders.h"
#include "world/player_translation.h"

namespace gamecomic::render {

namespace {

constexpr int kMaxFrameSide = 8192;
// The sprite atlas's side, or less where the GL allows less: a frame's sprites magnified four
// times (print pictures of crowded rooms) fit in it together.
constexpr int kSpriteAtlasSide = 4096;

// A sprite seen from above leans back by how far the eye is above it past 20 degrees, by 60
// degrees at most (radians).
constexpr double kUprightUpTo = 0.3490658503988659;
constexpr double kMostLean = 1.0471975511965976;

// Triangles are grouped in square cells of the map this wide, culled and ordered per frame.
constexpr float kCellSize = 256.0f;

// The attachments of the scene pass, in draw-buffer order.
struct AttachmentFormat {
  GLenum internalFormat;
  unsigned mask;
};
constexpr AttachmentFormat kAttachments[5] = {
    {GL_RGBA8, kColorBuffer},   {GL_R32F, kDepthBuffer},      {GL_R32UI, kIdBuffer},
    {GL_R8UI, kMaterialBuffer}, {GL_RGB10_A2, kNormalBuffer},
};

}  // namespace

PlayerTranslation translationForColor(const std::string& color) {
  return playerColorNamed(color).value_or(PlayerColor::kGreen);
}

int spriteRotation(const glm::dvec3& viewer, const glm::dvec3& thing, double angle) {
  // Doom: rot = (angle from viewer to thing - thing angle + 202.5 degrees) / 45 degrees.
  const double seen = degrees(std::atan2(thing.y - viewer.y, thing.x - viewer.x));
  double relative = std::fmod(seen - angle + 202.5, 360.0);
  if (relative < 0) relative += 360.0;
  return std::clamp(static_cast<int>(relative / 45.0), 0, 7);
}

struct Renderer::Impl {
  const RenderScene& scene;
  struct ScenePass {
    GLuint program = 0;
    GLint viewProjection = -1, eye = -1, forward = -1, spriteMagnify = -1;
  };
  ScenePass scenePasses[2];  // opaque, then alpha-tested (masked walls and sprites)
  GLuint resolveProgram = 0;
  // The mesh's triangles by cell of the map, opaque and masked apart.
  struct Cell {
    glm::vec3 lo{0.0f}, hi{0.0f};
    GLsizei count[2] = {0, 0};
    size_t offset[2] = {0, 0};  // bytes into the index buffer
  };
  std::vector<Cell> cells;
  GLuint meshArray = 0, meshBuffer = 0, meshIndexBuffer = 0;
  GLuint spriteArray = 0, spriteBuffer = 0;
  GLuint emptyArray = 0;
  GLuint worldAtlas = 0, spriteAtlas = 0, colormapTexture = 0;
  GLuint translationTexture = 0;  // kGreenRampSize x kPlayerColorCount: each colour's green ramp
  GLint resolveSamples = -1;

  // Where each sprite picture lies in the sprite atlas, uploaded on first use.
  int spriteAtlasSide = kSpriteAtlasSide;
  ShelfPacker spritePacker{kSpriteAtlasSide, kSpriteAtlasSide};
  std::unordered_map<int, ShelfPacker::Place> spritePlaces;  // by picture * 8 + magnification
  int spriteMagnify = 1;                                     // the frame being built's

  // Frame targets, remade when the size or the sample count changes.
  int targetWidth = 0, targetHeight = 0, targetSamples = 0;
  GLuint sceneFramebuffer = 0, resolveFramebuffer = 0;
  GLuint sceneTextures[5] = {};
  GLuint sceneDepth = 0;
  GLuint resolveBuffers[5] = {};
  GLint maxSamples = 1;

  std::vector<GpuVertex> spriteVertices;
  std::vector<uint32_t> packedNormals;
  std::vector<uint8_t> edgeScratch;
  std::vector<std::pair<float, int>> visibleCells;
  std::vector<GLsizei> drawCounts;
  std::vector<const void*> drawOffsets;

  explicit Impl(const RenderScene& s) : scene(s) {}

  void upload();
  void makeTargets(int width, int height, int samples);
  void releaseTargets();
  // The picture's place in the sprite atlas at spriteMagnify, uploaded there first if it is not
  // yet; nullopt when the atlas has no room left for it.
  std::optional<ShelfPacker::Place> spritePlace(int picture);
  // Every picture in the atlas at spriteMagnify: beside those earlier frames left when there is
  // room, else in an atlas started again with these alone, tallest first. False when even then
  // they do not fit.
  bool placeSprites(const std::vector<const SpriteRotation*>& rotations);
  std::vector<const SpriteRotation*> spriteRotations(const Camera& camera,
                                                     std::span<const SpriteInstance> sprites) const;
  void buildSprites(const Camera& camera, std::span<const SpriteInstance> sprites,
                    const std::vector<const SpriteRotation*>& rotations);
};

void Renderer::Impl::upload() {
  for (int pass = 0; pass < 2; ++pass) {
    ScenePass& program = scenePasses[pass];
    program.program = linkProgram(
        {shaders::kSceneVertex},
        {"#version 330 core\n", pass ? "#define ALPHA_TEST 1\n" : "#define ALPHA_TEST 0\n",
         shaders::kSceneFragment});
    program.viewProjection = glGetUniformLocation(program.program, "uViewProjection");
    program.eye = glGetUniformLocation(program.program, "uEye");
    program.forward = glGetUniformLocation(program.program, "uForward");
    program.spriteMagnify = glGetUniformLocation(program.program, "uSpriteMagnify");
    glUseProgram(program.program);
    glUniform1i(glGetUniformLocation(program.program, "uWorldAtlas"), 0);
    glUniform1i(glGetUniformLocation(program.program, "uSpriteAtlas"), 1);
    glUniform1i(glGetUniformLocation(program.program, "uColormap"), 2);
    glUniform1i(glGetUniformLocation(program.program, "uTranslations"), 3);
  }
  resolveProgram = linkProgram({shaders::kFullScreenVertex}, {shaders::kResolveFragment});
  glUseProgram(resolveProgram);
  resolveSamples = glGetUniformLocation(resolveProgram, "uSamples");
  const char* resolveInputs[5] = {"uColor", "uDepth", "uIds", "uMaterial", "uNormal"};
  for (int i = 0; i < 5; ++i)
    glUniform1i(glGetUniformLocation(resolveProgram, resolveInputs[i]), i);

  GLint maxColorSamples = 1, maxIntegerSamples = 1, maxTextureSize = 4096;
  glGetIntegerv(GL_MAX_COLOR_TEXTURE_SAMPLES, &maxColorSamples);
  glGetIntegerv(GL_MAX_INTEGER_SAMPLES, &maxIntegerSamples);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTextureSize);
  maxSamples = std::max(1, std::min(maxColorSamples, maxIntegerSamples));

  // The colour of every (light level, palette index) pair.
  if (scene.colormap.size() < 34 * 256)
    throw std::invalid_argument("renderer: COLORMAP needs 34 maps");
  std::vector<uint8_t> colormapColors(34 * 256 * 4);
  for (size_t level = 0; level < 34; ++level) {
    for (size_t i = 0; i < 256; ++i) {
      const uint8_t index = scene.colormap[level * 256 + i];
      uint8_t* texel = &colormapColors[(level * 256 + i) * 4];
      texel[0] = scene.palette[index * 3u];
      texel[1] = scene.palette[index * 3u + 1];
      texel[2] = scene.palette[index * 3u + 2];
      texel[3] = 255;
    }
  }
  glGenTextures(1, &colormapTexture);
  glBindTexture(GL_TEXTURE_2D, colormapTexture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 256, 34, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               colormapColors.data());

  // Every player colour's translation of the green ramp, one row a colour.
  std::vector<uint8_t> translations;
  for (int color = 0; color < kPlayerColorCount; ++color) {
    const auto table = world::playerTranslation(scene.palette, static_cast<PlayerColor>(color));
    translations.insert(translations.end(), table.begin() + world::kGreenRampFirst,
                        table.begin() + world::kGreenRampFirst + world::kGreenRampSize);
  }
  glGenTextures(1, &translationTexture);
  glBindTexture(GL_TEXTURE_2D, translationTexture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8UI, world::kGreenRampSize, kPlayerColorCount, 0,
               GL_RED_INTEGER, GL_UNSIGNED_BYTE, translations.data());

  // The world atlas: every picture, tallest first, in shelves 4096 texels wide (or narrower
  // where the GL allows less).
  const int atlasWidth = std::min(4096, maxTextureSize);
  std::vector<int> order(scene.pictures.size());
  std::iota(order.begin(), order.end(), 0);
  for (const IndexedPicture& picture : scene.pictures) checkPicture(picture, "texture");
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return scene.pictures[static_cast<size_t>(a)].height >
           scene.pictures[static_cast<size_t>(b)].height;
  });
  ShelfPacker packer(atlasWidth, maxTextureSize);
  std::vector<ShelfPacker::Place> places(scene.pictures.size());
  for (int i : order) {
    const IndexedPicture& picture = scene.pictures[static_cast<size_t>(i)];
    const auto place = packer.place(picture.width, picture.height);
    if (!place) throw std::runtime_error("renderer: the map's textures do not fit in one atlas");
    places[static_cast<size_t>(i)] = *place;
  }
  const int atlasHeight = std::max(1, packer.usedHeight());
  glGenTextures(1, &worldAtlas);
  glBindTexture(GL_TEXTURE_2D, worldAtlas);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  std::vector<uint8_t> empty(static_cast<size_t>(atlasWidth) * atlasHeight * 2, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RG8UI, atlasWidth, atlasHeight, 0, GL_RG_INTEGER,
               GL_UNSIGNED_BYTE, empty.data());
  for (size_t i = 0; i < scene.pictures.size(); ++i) {
    const IndexedPicture& picture = scene.pictures[i];
    const std::vector<uint8_t> texels = pictureTexels(picture);
    glTexSubImage2D(GL_TEXTURE_2D, 0, places[i].x, places[i].y, picture.width, picture.height,
                    GL_RG_INTEGER, GL_UNSIGNED_BYTE, texels.data());
  }

  spriteAtlasSide = std::min(kSpriteAtlasSide, maxTextureSize);
  spritePacker = ShelfPacker(spriteAtlasSide, spriteAtlasSide);
  glGenTextures(1, &spriteAtlas);
  glBindTexture(GL_TEXTURE_2D, spriteAtlas);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RG8UI, spriteAtlasSide, spriteAtlasSide, 0, GL_RG_INTEGER,
               GL_UNSIGNED_BYTE, nullptr);

  // The mesh in the GPU layout. Each surface gets vertices of its own, since the atlas place,
  // light and material travel with the vertex.
  std::vector<GpuVertex> vertices;
  std::vector<uint32_t> indices;
  vertices.reserve(scene.vertices.size());
  indices.reserve(scene.indices.size());
  std::vector<bool> triangleMasked;
  std::vector<uint32_t> emittedAs(scene.vertices.size(), 0);
  std::vector<uint32_t> emittedFor(scene.vertices.size(), 0);
  uint32_t surfaceStamp = 0;
  for (const SceneSurface& surface : scene.surfaces) {
    ++surfaceStamp;
    if (surface.picture < 0 || static_cast<size_t>(surface.picture) >= scene.pictures.size() ||
        surface.firstIndex + static_cast<uint64_t>(surface.indexCount) > scene.indices.size()) {
      throw std::invalid_argument("renderer: a surface points outside the scene");
    }
    const IndexedPicture& picture = scene.pictures[static_cast<size_t>(surface.picture)];
    const ShelfPacker::Place place = places[static_cast<size_t>(surface.picture)];
    GpuVertex v{};
    v.rect[0] = static_cast<uint16_t>(place.x);
    v.rect[1] = static_cast<uint16_t>(place.y);
    v.rect[2] = static_cast<uint16_t>(picture.width);
    v.rect[3] = static_cast<uint16_t>(picture.height);
    v.info[0] = static_cast<uint8_t>(std::clamp(surface.light, 0, 255));
    v.info[1] = static_cast<uint8_t>(surface.material);
    v.info[2] = static_cast<uint8_t>((surface.material == Material::kSky ? shaders::kFlagSky : 0u) |
                                     (surface.masked ? shaders::kFlagClampV : 0u));
    v.info[3] = 0;
    v.entity = 0;
    for (uint32_t k = 0; k < surface.indexCount; ++k) {
      const uint32_t source = scene.indices[surface.firstIndex + k];
      if (source >= scene.vertices.size())
        throw std::invalid_argument("renderer: an index points outside the scene");
      if (emittedFor[source] != surfaceStamp) {
        const SceneVertex& from = scene.vertices[source];
        std::memcpy(v.position, &from.position, sizeof v.position);
        std::memcpy(v.texel, &from.texel, sizeof v.texel);
        std::memcpy(v.normal, &from.normal, sizeof v.normal);
        emittedFor[source] = surfaceStamp;
        emittedAs[source] = static_cast<uint32_t>(vertices.size());
        vertices.push_back(v);
      }
      indices.push_back(emittedAs[source]);
    }
    triangleMasked.resize(indices.size() / 3, surface.masked);
  }
  // Triangles to cells, each cell's opaque triangles then its masked ones apart.
  std::map<std::pair<int, int>, int> cellOf;
  std::vector<std::vector<uint32_t>> cellTriangles[2];
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const GpuVertex* corner[3] = {&vertices[indices[t]], &vertices[indices[t + 1]],
                                  &vertices[indices[t + 2]]};
    const float cx =
        (corner[0]->position[0] + corner[1]->position[0] + corner[2]->position[0]) / 3.0f;
    const float cy =
        (corner[0]->position[1] + corner[1]->position[1] + corner[2]->position[1]) / 3.0f;
    const std::pair<int, int> key(static_cast<int>(std::floor(cx / kCellSize)),
                                  static_cast<int>(std::floor(cy / kCellSize)));
    const auto [it, added] = cellOf.emplace(key, static_cast<int>(cells.size()));
    if (added) {
      Cell cell;
      cell.lo = glm::vec3(corner[0]->position[0], corner[0]->position[1], corner[0]->position[2]);
      cell.hi = cell.lo;
      cells.push_back(cell);
      cellTriangles[0].emplace_back();
      cellTriangles[1].emplace_back();
    }
    Cell& cell = cells[static_cast<size_t>(it->second)];
    for (const GpuVertex* v : corner) {
      const glm::vec3 p(v->position[0], v->position[1], v->position[2]);
      cell.lo = glm::min(cell.lo, p);
      cell.hi = glm::max(cell.hi, p);
    }
    const int pass = triangleMasked[t / 3] ? 1 : 0;
    auto& into = cellTriangles[pass][static_cast<size_t>(it->second)];
    into.insert(into.end(), {indices[t], indices[t + 1], indices[t + 2]});
  }
  std::vector<uint32_t> ordered;
  ordered.reserve(indices.size());
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t c = 0; c < cells.size(); ++c) {
      cells[c].offset[pass] = ordered.size() * sizeof(uint32_t);
      cells[c].count[pass] = static_cast<GLsizei>(cellTriangles[pass][c].size());
      ordered.insert(ordered.end(), cellTriangles[pass][c].begin(), cellTriangles[pass][c].end());
    }
  }
  indices = std::move(ordered);
  glGenVertexArrays(1, &meshArray);
  glBindVertexArray(meshArray);
  glGenBuffers(1, &meshBuffer);
  glBindBuffer(GL_ARRAY_BUFFER, meshBuffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(GpuVertex)),
               vertices.data(), GL_STATIC_DRAW);
  setVertexLayout();
  glGenBuffers(1, &meshIndexBuffer);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, meshIndexBuffer);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(uint32_t)),
               indices.data(), GL_STATIC_DRAW);

  glGenVertexArrays(1, &spriteArray);
  glBindVertexArray(spriteArray);
  glGenBuffers(1, &spriteBuffer);
  glBindBuffer(GL_ARRAY_BUFFER, spriteBuffer);
  setVertexLayout();

  glGenVertexArrays(1, &emptyArray);
  glBindVertexArray(0);
}

void Renderer::Impl::releaseTargets() {
  if (sceneFramebuffer) glDeleteFramebuffers(1, &sceneFramebuffer);
  if (resolveFramebuffer) glDeleteFramebuffers(1, &resolveFramebuffer);
  glDeleteTextures(5, sceneTextures);
  glDeleteRenderbuffers(5, resolveBuffers);
  if (sceneDepth) glDeleteRenderbuffers(1, &sceneDepth);
  sceneFramebuffer = resolveFramebuffer = sceneDepth = 0;
  for (int i = 0; i < 5; ++i) sceneTextures[i] = resolveBuffers[i] = 0;
  targetWidth = targetHeight = targetSamples = 0;
}

void Renderer::Impl::makeTargets(int width, int height, int samples) {
  if (width == targetWidth && height == targetHeight && samples == targetSamples) return;
  releaseTargets();
  const bool multisampled = samples > 1;
  const GLenum target = multisampled ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
  glGenFramebuffers(1, &sceneFramebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, sceneFramebuffer);
  glGenTextures(5, sceneTextures);
  for (int i = 0; i < 5; ++i) {
    glBindTexture(target, sceneTextures[i]);
    if (multisampled) {
      glTexImage2DMultisample(target, samples, kAttachments[i].internalFormat, width, height,
                              GL_TRUE);
    } else {
      glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glTexStorage2D(target, 1, kAttachments[i].internalFormat, width, height);
    }
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i), target,
                           sceneTextures[i], 0);
  }
  glGenRenderbuffers(1, &sceneDepth);
  glBindRenderbuffer(GL_RENDERBUFFER, sceneDepth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, multisampled ? samples : 0,
                                   GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, sceneDepth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("renderer: the scene framebuffer is incomplete");
  }
  if (multisampled) {
    glGenFramebuffers(1, &resolveFramebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, resolveFramebuffer);
    glGenRenderbuffers(5, resolveBuffers);
    for (int i = 0; i < 5; ++i) {
      glBindRenderbuffer(GL_RENDERBUFFER, resolveBuffers[i]);
      glRenderbufferStorage(GL_RENDERBUFFER, kAttachments[i].internalFormat, width, height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i),
                                GL_RENDERBUFFER, resolveBuffers[i]);
    }
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("renderer: the resolve framebuffer is incomplete");
    }
  }
  targetWidth = width;
  targetHeight = height;
  targetSamples = samples;
}

std::optional<ShelfPacker::Place> Renderer::Impl::spritePlace(int pictureIndex) {
  const int key = pictureIndex * 8 + spriteMagnify;
  if (auto found = spritePlaces.find(key); found != spritePlaces.end()) return found->second;
  const IndexedPicture& picture = scene.spritePictures[static_cast<size_t>(pictureIndex)];
  checkPicture(picture, "sprite");
  const int width = picture.width * spriteMagnify;
  const int height = picture.height * spriteMagnify;
  const auto place = spritePacker.place(width, height);
  if (!place) return std::nullopt;
  std::vector<uint8_t> texels = pictureTexels(picture);
  for (int magnified = 1; magnified < spriteMagnify; magnified *= 2)
    texels = scale2x(texels, picture.width * magnified, picture.height * magnified);
  glBindTexture(GL_TEXTURE_2D, spriteAtlas);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, place->x, place->y, width, height, GL_RG_INTEGER,
                  GL_UNSIGNED_BYTE, texels.data());
  spritePlaces.emplace(key, *place);
  return place;
}

bool Renderer::Impl::placeSprites(const std::vector<const SpriteRotation*>& rotations) {
  const auto placed = [&](const SpriteRotation* rotation) {
    return spritePlace(rotation->picture).has_value();
  };
  if (std::all_of(rotations.begin(), rotations.end(), placed)) return true;
  std::vector<int> pictures;
  for (const SpriteRotation* rotation : rotations) pictures.push_back(rotation->picture);
  std::sort(pictures.begin(), pictures.end());
  pictures.erase(std::unique(pictures.begin(), pictures.end()), pictures.end());
  std::stable_sort(pictures.begin(), pictures.end(), [&](int a, int b) {
    return scene.spritePictures[static_cast<size_t>(a)].height >
           scene.spritePictures[static_cast<size_t>(b)].height;
  });
  spritePacker.clear();
  spritePlaces.clear();
  return std::all_of(pictures.begin(), pictures.end(),
                     [&](int picture) { return spritePlace(picture).has_value(); });
}

std::vector<const SpriteRotation*> Renderer::Impl::spriteRotations(
    const Camera& camera, std::span<const SpriteInstance> sprites) const {
  std::vector<const SpriteRotation*> rotations;
  rotations.reserve(sprites.size());
  for (const SpriteInstance& sprite : sprites) {
    const auto frame = scene.spriteFrames.find(sprite.sprite + sprite.frame);
    if (frame == scene.spriteFrames.end()) {
      throw std::invalid_argument("renderer: no sprite frame " + sprite.sprite + sprite.frame);
    }
    const SpriteRotation& rotation = frame->second[static_cast<size_t>(
        spriteRotation(camera.position, sprite.position, sprite.angle))];
    if (rotation.picture < 0 ||
        static_cast<size_t>(rotation.picture) >= scene.spritePictures.size()) {
      throw std::invalid_argument("renderer: sprite frame " + sprite.sprite + sprite.frame +
                                  " lacks a rotation");
    }
    rotations.push_back(&rotation);
  }
  return rotations;
}

void Renderer::Impl::buildSprites(const Camera& camera, std::span<const SpriteInstance> sprites,
                                  const std::vector<const SpriteRotation*>& rotations) {
  const glm::dvec3 right = camera.right();
  const glm::dvec3 forward = camera.forward();
  glm::vec3 facing(-forward.x, -forward.y, 0.0);
  facing = glm::length(facing) > 0 ? glm::normalize(facing) : glm::vec3(0, 0, 1);
  spriteVertices.clear();
  spriteVertices.reserve(sprites.size() * 6);
  for (size_t i = 0; i < sprites.size(); ++i) {
    const SpriteInstance& sprite = sprites[i];
    const SpriteRotation& rotation = *rotations[i];
    const IndexedPicture& picture = scene.spritePictures[static_cast<size_t>(rotation.picture)];
    const ShelfPacker::Place place = spritePlaces.at(rotation.picture * 8 + spriteMagnify);
    // Doom: the left edge is leftOffset left of the thing; mirrored, the picture turns over
    // about the thing's position.
    const double left =
        rotation.mirrored ? -(picture.width - picture.leftOffset) : -picture.leftOffset;
    const double top = sprite.position.z + picture.topOffset;
    // Seen from high above, an upright picture shrinks to a sliver that reads as a body on the
    // floor: it leans back about its feet to face the eye, as an artist draws a figure seen from
    // a height. Seen from about level or below, it stands.
    const glm::dvec3 centre = sprite.position + glm::dvec3(0, 0, picture.topOffset / 2.0);
    const glm::dvec3 toEye = camera.position - centre;
    const double across = glm::dot(glm::dvec2(toEye), glm::dvec2(facing));
    const double lean =
        across > 0 ? std::clamp(std::atan2(toEye.z, across) - kUprightUpTo, 0.0, kMostLean) : 0.0;
    const glm::dvec3 upright =
        std::cos(lean) * glm::dvec3(0, 0, 1) - std::sin(lean) * glm::dvec3(facing);
    const glm::dvec3 leftEdge = sprite.position + right * left;
    const glm::dvec3 rightEdge = leftEdge + right * static_cast<double>(picture.width);
    const float uLeft = rotation.mirrored ? static_cast<float>(picture.width) : 0.0f;
    const float uRight = rotation.mirrored ? 0.0f : static_cast<float>(picture.width);
    GpuVertex v{};
    v.rect[0] = static_cast<uint16_t>(place.x);
    v.rect[1] = static_cast<uint16_t>(place.y);
    v.rect[2] = static_cast<uint16_t>(picture.width);
    v.rect[3] = static_cast<uint16_t>(picture.height);
    v.info[0] = static_cast<uint8_t>(std::clamp(sprite.light, 0, 255));
    v.info[1] = static_cast<uint8_t>(Material::kSprite);
    v.info[2] = static_cast<uint8_t>(shaders::kFlagSprite |
                                     (sprite.fullBright ? shaders::kFlagFullBright : 0u));
    v.info[3] = static_cast<uint8_t>(sprite.translation);
    v.entity = static_cast<uint32_t>(sprite.entity + 1);
    std::memcpy(v.normal, &facing, sizeof v.normal);
    auto corner = [&](const glm::dvec3& edge, double z, float u, float t) {
      const glm::dvec3 at = edge + upright * (z - sprite.position.z);
      v.position[0] = static_cast<float>(at.x);
      v.position[1] = static_cast<float>(at.y);
      v.position[2] = static_cast<float>(at.z);
      v.texel[0] = u;
      v.texel[1] = t;
      spriteVertices.push_back(v);
    };
    const double bottom = top - picture.height;
    const auto h = static_cast<float>(picture.height);
    corner(leftEdge, top, uLeft, 0);
    corner(leftEdge, bottom, uLeft, h);
    corner(rightEdge, bottom, uRight, h);
    corner(leftEdge, top, uLeft, 0);
    corner(rightEdge, bottom, uRight, h);
    corner(rightEdge, top, uRight, 0);
  }
}

Renderer::Renderer(GlContext& context, const RenderScene& scene)
    : impl_(std::make_unique<Impl>(scene)) {
  context.makeCurrent();
  impl_->upload();
}

Renderer::~Renderer() {
  Impl& s = *impl_;
  s.releaseTargets();
  glDeleteProgram(s.scenePasses[0].program);
  glDeleteProgram(s.scenePasses[1].program);
  glDeleteProgram(s.resolveProgram);
  glDeleteBuffers(1, &s.meshBuffer);
  glDeleteBuffers(1, &s.meshIndexBuffer);
  glDeleteBuffers(1, &s.spriteBuffer);
  glDeleteVertexArrays(1, &s.meshArray);
  glDeleteVertexArrays(1, &s.spriteArray);
  glDeleteVertexArrays(1, &s.emptyArray);
  const GLuint textures[4] = {s.worldAtlas, s.spriteAtlas, s.colormapTexture, s.translationTexture};
  glDeleteTextures(4, textures);
}

bool Renderer::hasSpriteFrame(const std::string& sprite, char frame) const {
  return impl_->scene.spriteFrames.count(sprite + frame) > 0;
}

FrameBuffers Renderer::render(const Camera& camera, std::span<const SpriteInstance> sprites,
                              const FrameRequest& request) {
  FrameBuffers out;
  render(camera, sprites, request, out);
  return out;
}

void Renderer::render(const Camera& camera, std::span<const SpriteInstance> sprites,
                      const FrameRequest& request, FrameBuffers& out) {
  Impl& s = *impl_;
  if (request.width < 1 || request.height < 1 || request.width > kMaxFrameSide ||
      request.height > kMaxFrameSide) {
    throw std::invalid_argument("renderer: frame size " + std::to_string(request.width) + "x" +
                                std::to_string(request.height) + " is outside 1..8192");
  }
  // Anti-aliasing only changes colour: a frame without colour needs none.
  const Antialiasing antialiasing =
      (request.buffers & kColorBuffer) ? request.antialiasing : Antialiasing::kNone;
  const int samples = antialiasing == Antialiasing::kMultisample ? std::min(4, s.maxSamples) : 1;
  if (request.spriteMagnify != 1 && request.spriteMagnify != 2 && request.spriteMagnify != 4) {
    throw std::invalid_argument("renderer: sprites magnify 1, 2 or 4 times, not " +
                                std::to_string(request.spriteMagnify));
  }
  s.makeTargets(request.width, request.height, samples);
  // Sprites that do not fit magnified together are drawn less magnified.
  const std::vector<const SpriteRotation*> rotations = s.spriteRotations(camera, sprites);
  for (s.spriteMagnify = request.spriteMagnify; !s.placeSprites(rotations); s.spriteMagnify /= 2) {
    if (s.spriteMagnify == 1) {
      throw ViewTooCrowded("its " + std::to_string(sprites.size()) +
                           " sprites do not fit together in the renderer's sprite atlas of " +
                           std::to_string(s.spriteAtlasSide) + "x" +
                           std::to_string(s.spriteAtlasSide) + " texels, even unmagnified");
    }
  }
  s.buildSprites(camera, sprites, rotations);

  // Edge anti-aliasing finds edges in the depth, id and material buffers.
  unsigned drawn = request.buffers;
  if (antialiasing == Antialiasing::kEdges) drawn |= kDepthBuffer | kIdBuffer | kMaterialBuffer;
  GLenum drawBuffers[5];
  for (int i = 0; i < 5; ++i) {
    drawBuffers[i] =
        (drawn & kAttachments[i].mask) ? GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i) : GL_NONE;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, s.sceneFramebuffer);
  glDrawBuffers(5, drawBuffers);
  glViewport(0, 0, request.width, request.height);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  if (samples > 1) glEnable(GL_MULTISAMPLE);
  const GLfloat black[4] = {0, 0, 0, 1};
  const GLfloat zero[4] = {0, 0, 0, 0};
  const GLuint none[4] = {0, 0, 0, 0};
  if (drawBuffers[0] != GL_NONE) glClearBufferfv(GL_COLOR, 0, black);
  if (drawBuffers[1] != GL_NONE) glClearBufferfv(GL_COLOR, 1, zero);
  if (drawBuffers[2] != GL_NONE) glClearBufferuiv(GL_COLOR, 2, none);
  if (drawBuffers[3] != GL_NONE) glClearBufferuiv(GL_COLOR, 3, none);
  if (drawBuffers[4] != GL_NONE) glClearBufferfv(GL_COLOR, 4, zero);
  glClear(GL_DEPTH_BUFFER_BIT);

  const glm::mat4 viewProjection =
      gamecomic::viewProjection(camera, request.width, request.height, true);
  const glm::vec3 eye(camera.position);
  const glm::vec3 forward(camera.forward());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, s.worldAtlas);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, s.spriteAtlas);
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, s.colormapTexture);
  glActiveTexture(GL_TEXTURE3);
  glBindTexture(GL_TEXTURE_2D, s.translationTexture);

  // The cells in view, nearest first, so that depth tests spare the shading of hidden walls.
  const std::array<glm::vec4, 6> planes = frustumPlanes(viewProjection);
  s.visibleCells.clear();
  for (size_t c = 0; c < s.cells.size(); ++c) {
    const Impl::Cell& cell = s.cells[c];
    if (!boxInFrustum(planes, cell.lo, cell.hi)) continue;
    const glm::vec3 nearest = glm::clamp(eye, cell.lo, cell.hi);
    s.visibleCells.emplace_back(glm::dot(nearest - eye, nearest - eye), static_cast<int>(c));
  }
  std::sort(s.visibleCells.begin(), s.visibleCells.end());
  for (int pass = 0; pass < 2; ++pass) {
    const Impl::ScenePass& program = s.scenePasses[pass];
    glUseProgram(program.program);
    glUniformMatrix4fv(program.viewProjection, 1, GL_FALSE, &viewProjection[0][0]);
    glUniform3fv(program.eye, 1, &eye[0]);
    glUniform3fv(program.forward, 1, &forward[0]);
    glUniform1i(program.spriteMagnify, s.spriteMagnify);
    s.drawCounts.clear();
    s.drawOffsets.clear();
    for (const auto& [distance, c] : s.visibleCells) {
      const Impl::Cell& cell = s.cells[static_cast<size_t>(c)];
      if (cell.count[pass] == 0) continue;
      s.drawCounts.push_back(cell.count[pass]);
      s.drawOffsets.push_back(reinterpret_cast<const void*>(cell.offset[pass]));
    }
    if (!s.drawCounts.empty()) {
      glBindVertexArray(s.meshArray);
      glMultiDrawElements(GL_TRIANGLES, s.drawCounts.data(), GL_UNSIGNED_INT, s.drawOffsets.data(),
                          static_cast<GLsizei>(s.drawCounts.size()));
    }
  }
  // Sprites last, with the alpha-tested program still bound.
  if (!s.spriteVertices.empty()) {
    glBindVertexArray(s.spriteArray);
    glBindBuffer(GL_ARRAY_BUFFER, s.spriteBuffer);
    glBufferData(GL_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(s.spriteVertices.size() * sizeof(GpuVertex)),
                 s.spriteVertices.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(s.spriteVertices.size()));
  }

  GLuint readFramebuffer = s.sceneFramebuffer;
  if (samples > 1) {
    glBindFramebuffer(GL_FRAMEBUFFER, s.resolveFramebuffer);
    glDrawBuffers(5, drawBuffers);
    glDisable(GL_DEPTH_TEST);
    glUseProgram(s.resolveProgram);
    glUniform1i(s.resolveSamples, samples);
    for (int i = 0; i < 5; ++i) {
      glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(i));
      glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, s.sceneTextures[i]);
    }
    glBindVertexArray(s.emptyArray);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    readFramebuffer = s.resolveFramebuffer;
  }
  out.width = request.width;
  out.height = request.height;
  const size_t pixels = out.pixelCount();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, readFramebuffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  auto read = [&](int attachment, GLenum format, GLenum type, void* data) {
    glReadBuffer(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(attachment));
    glReadPixels(0, 0, request.width, request.height, format, type, data);
  };
  auto take = [&](unsigned mask, auto& vector, size_t size) {
    if (drawn & mask) {
      vector.resize(size);
    } else {
      vector.clear();
    }
    return (drawn & mask) != 0;
  };
  if (take(kColorBuffer, out.color, pixels * 4))
    read(0, GL_RGBA, GL_UNSIGNED_BYTE, out.color.data());
  if (take(kDepthBuffer, out.depth, pixels)) read(1, GL_RED, GL_FLOAT, out.depth.data());
  if (take(kIdBuffer, out.ids, pixels)) read(2, GL_RED_INTEGER, GL_UNSIGNED_INT, out.ids.data());
  if (take(kMaterialBuffer, out.material, pixels))
    read(3, GL_RED_INTEGER, GL_UNSIGNED_BYTE, out.material.data());
  if (take(kNormalBuffer, out.normals, pixels * 3)) {
    // Normals travel as 10 bits a component, n * 0.5 + 0.5.
    s.packedNormals.resize(pixels);
    read(4, GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, s.packedNormals.data());
    static const std::array<float, 1024> kDecoded = [] {
      std::array<float, 1024> table{};
      for (size_t v = 0; v < table.size(); ++v) {
        const float value = static_cast<float>(v) * (2.0f / 1023.0f) - 1.0f;
        // Snap the half-step error of 0 (the axis-aligned walls and flats of Doom) away.
        table[v] = std::abs(value) > 1.5f / 1023.0f ? value : 0.0f;
      }
      return table;
    }();
    float* normal = out.normals.data();
    for (size_t i = 0; i < pixels; ++i, normal += 3) {
      const uint32_t packed = s.packedNormals[i];
      if ((packed >> 30) == 0) {  // nothing drawn
        normal[0] = normal[1] = normal[2] = 0.0f;
        continue;
      }
      normal[0] = kDecoded[packed & 0x3ffu];
      normal[1] = kDecoded[(packed >> 10) & 0x3ffu];
      normal[2] = kDecoded[(packed >> 20) & 0x3ffu];
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR)
    throw std::runtime_error("renderer: OpenGL error " + std::to_string(error));
  if (antialiasing == Antialiasing::kEdges) {
    antialiasEdges(out, s.edgeScratch);
    // The buffers edge finding needed but the caller did not ask for.
    if (!(request.buffers & kDepthBuffer)) out.depth.clear();
    if (!(request.buffers & kIdBuffer)) out.ids.clear();
    if (!(request.buffers & kMaterialBuffer)) out.material.clear();
  }
}

}  // namespace gamecomic::render
