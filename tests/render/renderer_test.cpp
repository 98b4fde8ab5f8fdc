// The renderer on the test room: buffers agree with the camera's projection, depth is linear,
// light diminishes, sprites turn and mirror as Doom's do, and rows come out top first.
#include "render/renderer.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "render/atlas.h"
#include "render/edge_antialias.h"
#include "render/test_scene.h"

namespace gamecomic::render {
namespace {

using testing::roomScene;
using testing::testContext;

Camera roomCamera() {
  Camera camera;
  camera.position = {64, testing::kRoomWidth / 2, 41};
  camera.yaw = 0;
  return camera;
}

// Entity 6's TEST sprite, facing the room camera from 136 units ahead, a little to its left.
SpriteInstance spriteAhead() {
  SpriteInstance sprite;
  sprite.entity = 6;
  sprite.sprite = "TEST";
  sprite.position = {200, testing::kRoomWidth / 2 + 30, 0};
  sprite.angle = 180;
  return sprite;
}

size_t at(const FrameBuffers& frame, int x, int y) {
  return static_cast<size_t>(y) * frame.width + x;
}

// The room with a sprite "SUIT" drawn in the green ramp, as Doom's player suit is: column x of
// its 16 is palette index 0x70 + x (the test palette's green, shades 16 to 31).
RenderScene roomWithSuit() {
  RenderScene scene = roomScene();
  IndexedPicture suit;
  suit.width = 16;
  suit.height = 48;
  suit.leftOffset = 8;
  suit.topOffset = 48;
  for (int y = 0; y < suit.height; ++y)
    for (int x = 0; x < suit.width; ++x) suit.index.push_back(static_cast<uint8_t>(0x70 + x));
  suit.opaque.assign(suit.index.size(), 1);
  scene.spritePictures.push_back(suit);
  SpriteFrame frame;
  frame.fill({static_cast<int>(scene.spritePictures.size()) - 1, false});
  scene.spriteFrames["SUITA"] = frame;
  return scene;
}

// The share of an entity's pixels whose colour lies within 35 degrees of a hue and has a
// saturation of 0.15 or more.
double shareOfHue(const FrameBuffers& frame, uint32_t id, double hue) {
  size_t pixels = 0, inHue = 0;
  for (size_t i = 0; i < frame.pixelCount(); ++i) {
    if (frame.ids[i] != id) continue;
    ++pixels;
    const int r = frame.color[4 * i], g = frame.color[4 * i + 1], b = frame.color[4 * i + 2];
    const int high = std::max({r, g, b}), low = std::min({r, g, b});
    if (high == 0 || high - low < 0.15 * high) continue;
    const double range = high - low;
    const double h = high == r   ? 60 * std::fmod((g - b) / range + 6, 6.0)
                     : high == g ? 60 * ((b - r) / range + 2)
                                 : 60 * ((r - g) / range + 4);
    const double distance = std::fabs(h - hue);
    inHue += std::min(distance, 360 - distance) <= 35;
  }
  return pixels ? static_cast<double>(inHue) / pixels : 0;
}

TEST_CASE("a view of the room is neither blank nor one colour") {
  const RenderScene scene = roomScene();
  Renderer renderer(testContext(), scene);
  const FrameBuffers frame = renderer.render(roomCamera(), {}, {160, 120});
  std::set<uint32_t> colors;
  for (size_t i = 0; i < frame.pixelCount(); ++i) {
    colors.insert(frame.color[4 * i] | frame.color[4 * i + 1] << 8 | frame.color[4 * i + 2] << 16);
  }
  CHECK(colors.size() > 8);
  for (size_t i = 0; i < frame.pixelCount(); ++i)
    REQUIRE(frame.material[i] != static_cast<uint8_t>(Material::kNone));
}

TEST_CASE("rows come out top first: ceiling above, floor below") {
  const RenderScene scene = roomScene();
  Renderer renderer(testContext(), scene);
  const FrameBuffers frame = renderer.render(roomCamera(), {}, {160, 120});
  CHECK(frame.material[at(frame, 80, 2)] == static_cast<uint8_t>(Material::kCeiling));
  CHECK(frame.material[at(frame, 80, 117)] == static_cast<uint8_t>(Material::kFloor));
  CHECK(frame.normals[at(frame, 80, 117) * 3 + 2] == Approx(1.0f));
  CHECK(frame.normals[at(frame, 80, 2) * 3 + 2] == Approx(-1.0f));
}

TEST_CASE("depth is the distance along the view axis and grows with distance") {
  const RenderScene scene = roomScene();
  Renderer renderer(testContext(), scene);
  Camera camera = roomCamera();
  const FrameBuffers near = renderer.render(camera, {}, {160, 120});
  // The centre looks at the far wall, kRoomLength - 64 units ahead.
  CHECK(near.depth[at(near, 80, 60)] == Approx(testing::kRoomLength - 64).margin(0.5));
  camera.position.x -= 40;
  const FrameBuffers far = renderer.render(camera, {}, {160, 120});
  CHECK(far.depth[at(far, 80, 60)] == Approx(near.depth[at(near, 80, 60)] + 40).margin(0.5));
  // Down the floor, depth grows row by row toward the horizon.
  for (int y = 119; y > 70; --y)
    CHECK(near.depth[at(near, 80, y - 1)] >= near.depth[at(near, 80, y)]);
}

TEST_CASE("a sprite in front of the camera shows in the id buffer where its projection says") {
  const RenderScene scene = roomScene();
  Renderer renderer(testContext(), scene);
  const Camera camera = roomCamera();
  const SpriteInstance sprite = spriteAhead();
  const FrameBuffers frame = renderer.render(camera, std::span(&sprite, 1), {160, 120});
  const auto middle = projectToPixel(camera, 160, 120, sprite.position + glm::dvec3(0, 0, 28));
  REQUIRE(middle);
  const int x = static_cast<int>(middle->x), y = static_cast<int>(middle->y);
  CHECK(frame.ids[at(frame, x, y)] == 7u);
  CHECK(frame.material[at(frame, x, y)] == static_cast<uint8_t>(Material::kSprite));
  CHECK(frame.depth[at(frame, x, y)] == Approx(middle->depth).margin(0.5));
  // Its feet and head project onto the edges of the id mask (the picture has a 2-texel frame).
  const auto feet = projectToPixel(camera, 160, 120, sprite.position + glm::dvec3(0, 0, 3));
  const auto head = projectToPixel(camera, 160, 120, sprite.position + glm::dvec3(0, 0, 53));
  REQUIRE(feet);
  REQUIRE(head);
  CHECK(frame.ids[at(frame, x, static_cast<int>(feet->y) - 1)] == 7u);
  CHECK(frame.ids[at(frame, x, static_cast<int>(head->y) + 1)] == 7u);
  CHECK(frame.ids[at(frame, x, static_cast<int>(feet->y) + 3)] == 0u);
  CHECK(frame.ids[at(frame, x, static_cast<int>(head->y) - 3)] == 0u);
  size_t covered = 0;
  for (uint32_t id : frame.ids) covered += id == 7u;
  CHECK(covered > 20);
}

TEST_CASE("a sprite seen from high above leans back to face the eye instead of shrinking") {
  const RenderScene scene = roomScene();
  Renderer renderer(testContext(), scene);
  const SpriteInstance sprite = spriteAhead();
  const glm::dvec3 centre = sprite.position + glm::dvec3(0, 0, 28);
  const Camera camera = lookAt(centre + glm::dvec3(-50, 0, 92), centre);
  const FrameBuffers frame = renderer.render(camera, std::span(&sprite, 1), {240, 240});
  int top = frame.height, bottom = -1;
  for (int y = 0; y < frame.height; ++y) {
    for (int x = 0; x < frame.width; ++x) {
      if (frame.ids[at(frame, x, y)] != 7u) continue;
      top = std::min(top, y);
      bottom = std::max(bottom, y);
    }
  }
  REQUIRE(bottom >= top);
  // Standing, its feet and head would be this many rows apart.
  const auto feet = projectToPixel(camera, 240, 240, sprite.position + glm::dvec3(0, 0, 3));
  const auto head = projectToPixel(camera, 240, 240, sprite.position + glm::dvec3(0, 0, 53));
  REQUIRE(feet);
  REQUIRE(head);
  const double standing = feet->y - head->y;
  CHECK(bottom - top > 1.5 * standing);
}

TEST_CASE("transparent texels of a sprite leave the world behind them") {
  const RenderScene scene = roomScene();
  Renderer renderer(testContext(), scene);
  const Camera camera = roomCamera();
  SpriteInstance sprite;
  sprite.entity = 0;
  sprite.sprite = "TEST";
  sprite.position = {104, testing::kRoomWidth / 2, 0};  // 40 units ahead: the frame is wide
  const FrameBuffers frame = renderer.render(camera, std::span(&sprite, 1), {320, 240});
  // The picture's outer two columns are transparent: just inside its left edge is world.
  const auto edge = projectToPixel(camera, 320, 240, sprite.position + glm::dvec3(0, 15.5, 28));
  const auto inner = projectToPixel(camera, 320, 240, sprite.position + glm::dvec3(0, 12, 28));
  REQUIRE(edge);
  REQUIRE(inner);
  CHECK(frame.ids[at(frame, static_cast<int>(edge->x), static_cast<int>(edge->y))] == 0u);
  CHECK(frame.ids[at(frame, static_cast<int>(inner->x), static_cast<int>(inner->y))] == 1u);
}

TEST_CASE("Scale2x turns a staircase of texels into a diagonal and invents no colour") {
  // Two bytes a texel (index, coverage): a 2x2 picture whose top-left and bottom-right are A.
  const std::vector<uint8_t> texels = {7, 255, 9, 255,  //
                                       9, 255, 7, 255};
  const std::vector<uint8_t> big = scale2x(texels, 2, 2);
  REQUIRE(big.size() == 4 * 4 * 2);
  auto index = [&](int x, int y) { return big[static_cast<size_t>(y * 4 + x) * 2]; };
  // The top-right texel (9) between two 7s along the diagonal keeps its outer corner and gives
  // its inner corner to the diagonal.
  CHECK(index(2, 0) == 9);
  CHECK(index(2, 1) == 7);
  CHECK(index(3, 1) == 9);
  for (size_t i = 0; i < big.size(); i += 2) {
    CHECK((big[i] == 7 || big[i] == 9));
    CHECK(big[i + 1] == 255);
  }
  // A flat picture stays flat.
  const std::vector<uint8_t> flat(3 * 3 * 2, 5);
  CHECK(scale2x(flat, 3, 3) == std::vector<uint8_t>(6 * 6 * 2, 5));
}

TEST_CASE("a sprite drawn magnified covers the same place") {
  const RenderScene scene = roomScene();
  Renderer renderer(testContext(), scene);
  const Camera camera = roomCamera();
  const SpriteInstance sprite = spriteAhead();
  auto covered = [&](int magnify) {
    FrameRequest request{640, 480};
    request.spriteMagnify = magnify;
    const FrameBuffers frame = renderer.render(camera, std::span(&sprite, 1), request);
    size_t count = 0;
    for (uint32_t id : frame.ids) count += id == 7u;
    return static_cast<double>(count);
  };
  const double plain = covered(1);
  REQUIRE(plain > 100);
  CHECK(covered(2) == Approx(plain).epsilon(0.05));
  CHECK(covered(4) == Approx(plain).epsilon(0.05));
  CHECK(covered(1) == plain);  // the plain pictures are still there after the magnified ones
  FrameRequest odd{64, 48};
  odd.spriteMagnify = 3;
  CHECK_THROWS_AS(renderer.render(camera, std::span(&sprite, 1), odd), std::invalid_argument);
}

TEST_CASE("the rotation drawn is the one facing the viewer, mirrored frames turned over") {
  const RenderScene scene = roomScene();
  Renderer renderer(testContext(), scene);
  const Camera camera = roomCamera();
  const glm::dvec3 place(160, testing::kRoomWidth / 2, 0);
  auto colorAt = [&](double angle, char frame, double dy) {
    SpriteInstance sprite;
    sprite.sprite = "TEST";
    sprite.frame = frame;
    sprite.position = place;
    sprite.angle = angle;
    sprite.fullBright = true;
    const FrameBuffers buffers = renderer.render(camera, std::span(&sprite, 1),
                                                 {160, 120, kAllBuffers, Antialiasing::kNone});
    const auto p = projectToPixel(camera, 160, 120, place + glm::dvec3(0, dy, 28));
    const size_t i = at(buffers, static_cast<int>(p->x), static_cast<int>(p->y));
    return std::array<int, 3>{buffers.color[4 * i], buffers.color[4 * i + 1],
                              buffers.color[4 * i + 2]};
  };
  auto expected = [&](int rotation, bool leftHalf) {
    uint8_t rgb[3];
    testing::paletteColor(scene,
                          testing::paletteIndex(testing::kSpriteHue0 + rotation % 2,
                                                rotation * 2 + (leftHalf ? 1 : 0)),
                          rgb);
    return std::array<int, 3>{rgb[0], rgb[1], rgb[2]};
  };
  // Facing the camera (west): rotation 1 (index 0). The picture's left half is on the
  // viewer's left, which is +y when looking east.
  CHECK(colorAt(180, 'A', 8) == expected(0, true));
  // Facing away: rotation 5.
  CHECK(colorAt(0, 'A', 8) == expected(4, true));
  // Facing north, seen from the west: its right side: rotation 3 (index 2); facing south,
  // rotation 7 (index 6).
  CHECK(colorAt(90, 'A', 8) == expected(2, true));
  CHECK(colorAt(270, 'A', 8) == expected(6, true));
  // Frame B draws rotation 7 as rotation 3 mirrored: the darker half moves to the right.
  CHECK(colorAt(270, 'B', 8) == expected(2, false));
  CHECK(colorAt(270, 'B', -8) == expected(2, true));
}

TEST_CASE("spriteRotation follows Doom's rule") {
  const glm::dvec3 viewer(0, 0, 0), thing(100, 0, 0);
  CHECK(spriteRotation(viewer, thing, 180) == 0);
  CHECK(spriteRotation(viewer, thing, 0) == 4);
  CHECK(spriteRotation(viewer, thing, 225) == 7);
  CHECK(spriteRotation(viewer, thing, 135) == 1);
  CHECK(spriteRotation(viewer, thing, 157) == 1);
  CHECK(spriteRotation(viewer, thing, 158) == 0);
}

TEST_CASE("light diminishes with distance and sector light") {
  const RenderScene bright = roomScene(192);
  Renderer renderer(testContext(), bright);
  Camera camera = roomCamera();
  camera.yaw = 0;
  const FrameBuffers frame =
      renderer.render(camera, {}, {160, 120, kAllBuffers, Antialiasing::kNone});
  // The floor near the camera (bottom rows) is brighter than the floor far away.
  auto luminance = [&](const FrameBuffers& f, int x, int y) {
    const size_t i = at(f, x, y) * 4;
    return f.color[i] + f.color[i + 1] + f.color[i + 2];
  };
  // Same checker cell colour on both samples is not guaranteed, so compare the brightest of a
  // row span.
  auto rowMax = [&](const FrameBuffers& f, int y) {
    int best = 0;
    for (int x = 0; x < f.width; ++x) {
      if (f.material[at(f, x, y)] == static_cast<uint8_t>(Material::kFloor))
        best = std::max(best, luminance(f, x, y));
    }
    return best;
  };
  CHECK(rowMax(frame, 118) > rowMax(frame, 66));
  const RenderScene dark = roomScene(96);
  Renderer darkRenderer(testContext(), dark);
  const FrameBuffers dim =
      darkRenderer.render(camera, {}, {160, 120, kAllBuffers, Antialiasing::kNone});
  CHECK(rowMax(frame, 100) > rowMax(dim, 100));
}

TEST_CASE("the sky stays put when the camera moves") {
  const RenderScene scene = roomScene();
  Renderer renderer(testContext(), scene);
  Camera camera = roomCamera();
  camera.position.x = testing::kRoomLength - 64;
  camera.pitch = 60;
  const FrameBuffers a = renderer.render(camera, {}, {160, 120, kAllBuffers, Antialiasing::kNone});
  camera.position.y += 8;
  const FrameBuffers b = renderer.render(camera, {}, {160, 120, kAllBuffers, Antialiasing::kNone});
  size_t sky = 0, same = 0;
  for (size_t i = 0; i < a.pixelCount(); ++i) {
    if (a.material[i] == static_cast<uint8_t>(Material::kSky) && b.material[i] == a.material[i]) {
      ++sky;
      same += std::equal(&a.color[4 * i], &a.color[4 * i + 4], &b.color[4 * i]);
    }
  }
  REQUIRE(sky > 100);
  CHECK(same == sky);
}

TEST_CASE("an id-only frame fills only the id buffer") {
  const RenderScene scene = roomScene();
  Renderer renderer(testContext(), scene);
  const FrameBuffers frame =
      renderer.render(roomCamera(), {}, {160, 120, kIdBuffer, Antialiasing::kNone});
  CHECK(frame.ids.size() == frame.pixelCount());
  CHECK(frame.color.empty());
  CHECK(frame.depth.empty());
}

TEST_CASE("a sprite frame the scene lacks is refused") {
  const RenderScene scene = roomScene();
  Renderer renderer(testContext(), scene);
  SpriteInstance sprite;
  sprite.sprite = "NOPE";
  CHECK_THROWS_WITH(renderer.render(roomCamera(), std::span(&sprite, 1), {16, 16}),
                    Catch::Contains("no sprite frame NOPEA"));
}

// The room with `count` more sprites "K<n>", each a picture of its own of width x height,
// opaque below its diagonal (a staircase, which Scale2x turns into a smooth edge).
RenderScene roomWithCrowd(int count, int width, int height) {
  RenderScene scene = roomScene();
  for (int n = 0; n < count; ++n) {
    IndexedPicture picture;
    picture.width = width;
    picture.height = height;
    picture.leftOffset = width / 2;
    picture.topOffset = height;
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        picture.index.push_back(
            static_cast<uint8_t>(testing::paletteIndex(testing::kSpriteHue0, n % 8)));
        picture.opaque.push_back(x * height <= y * width ? 1 : 0);
      }
    }
    scene.spritePictures.push_back(picture);
    SpriteFrame frame;
    frame.fill({static_cast<int>(scene.spritePictures.size()) - 1, false});
    scene.spriteFrames["K" + std::to_string(n) + "A"] = frame;
  }
  return scene;
}

// Sprites K0 .. K<count - 1>: K0 close ahead of the room camera, the others behind it.
std::vector<SpriteInstance> crowd(int count) {
  std::vector<SpriteInstance> sprites;
  for (int n = 0; n < count; ++n) {
    SpriteInstance sprite;
    sprite.entity = n;
    sprite.sprite = "K" + std::to_string(n);
    sprite.position = n == 0 ? glm::dvec3(110, testing::kRoomWidth / 2, 10)
                             : glm::dvec3(20, testing::kRoomWidth / 2, 0);
    sprites.push_back(sprite);
  }
  return sprites;
}

TEST_CASE("a crowd of sprites that fits the atlas together is drawn as magnified as asked") {
  const RenderScene scene = roomWithCrowd(100, 64, 96);
  Renderer renderer(testContext(), scene);
  FrameRequest request{640, 480};
  request.buffers = kIdBuffer;
  request.spriteMagnify = 4;
  const std::vector<SpriteInstance> sprites = crowd(100);
  const FrameBuffers alone = renderer.render(roomCamera(), std::span(sprites.data(), 1), request);
  request.spriteMagnify = 1;
  const FrameBuffers plain = renderer.render(roomCamera(), std::span(sprites.data(), 1), request);
  request.spriteMagnify = 2;
  const FrameBuffers twice = renderer.render(roomCamera(), std::span(sprites.data(), 1), request);
  // Magnification shows in the picture.
  REQUIRE(alone.ids != plain.ids);
  REQUIRE(alone.ids != twice.ids);
  request.spriteMagnify = 4;
  // 100 pictures 4 times magnified: 256 x 384 texels each.
  const FrameBuffers crowded = renderer.render(roomCamera(), sprites, request);
  CHECK(crowded.ids == alone.ids);
}

TEST_CASE("a frame of more sprites than the atlas holds is a clear error, not an internal one") {
  const RenderScene scene = roomWithCrowd(3000, 64, 96);
  Renderer renderer(testContext(), scene);
  FrameRequest request{64, 48};
  request.spriteMagnify = 4;
  const std::vector<SpriteInstance> sprites = crowd(3000);
  CHECK_THROWS_MATCHES(renderer.render(roomCamera(), sprites, request), ViewTooCrowded,
                       Catch::Matchers::Message(
                           "its 3000 sprites do not fit together in the renderer's sprite atlas "
                           "of 4096x4096 texels, even unmagnified"));
  // The next frame is drawn as ever.
  CHECK_NOTHROW(renderer.render(roomCamera(), std::span(sprites.data(), 1), request));
}

TEST_CASE("projecting the point the camera looks at gives the picture's centre") {
  Camera camera;
  camera.position = {10, 20, 30};
  camera.yaw = 30;
  camera.pitch = -10;
  const auto p = projectToPixel(camera, 200, 100, camera.position + camera.forward() * 100.0);
  REQUIRE(p);
  CHECK(p->x == Approx(100));
  CHECK(p->y == Approx(50));
  CHECK(p->depth == Approx(100));
  CHECK_FALSE(projectToPixel(camera, 200, 100, camera.position - camera.forward() * 100.0));
  const Camera looking = lookAt({0, 0, 0}, {0, 10, 10});
  CHECK(looking.yaw == Approx(90));
  CHECK(looking.pitch == Approx(45));
}

TEST_CASE("edge anti-aliasing changes colour only on the edges of the geometry") {
  const RenderScene scene = roomScene();
  Renderer renderer(testContext(), scene);
  SpriteInstance sprite;
  sprite.sprite = "TEST";
  sprite.position = {200, testing::kRoomWidth / 2, 0};
  const FrameBuffers plain = renderer.render(roomCamera(), std::span(&sprite, 1),
                                             {160, 120, kAllBuffers, Antialiasing::kNone});
  const FrameBuffers smooth = renderer.render(roomCamera(), std::span(&sprite, 1),
                                              {160, 120, kAllBuffers, Antialiasing::kEdges});
  CHECK(smooth.ids == plain.ids);
  CHECK(smooth.depth == plain.depth);
  size_t changed = 0;
  for (int y = 1; y + 1 < 120; ++y) {
    for (int x = 1; x + 1 < 160; ++x) {
      const size_t i = at(plain, x, y);
      if (std::equal(&plain.color[4 * i], &plain.color[4 * i + 4], &smooth.color[4 * i])) continue;
      ++changed;
      const bool edge = surfacesDiffer(plain, i, i + 1) || surfacesDiffer(plain, i, i - 1) ||
                        surfacesDiffer(plain, i, i + 160) || surfacesDiffer(plain, i, i - 160);
      CHECK(edge);
    }
  }
  CHECK(changed > 20);
}

TEST_CASE("multisampled colour keeps one surface's id, depth and material per pixel") {
  const RenderScene scene = roomScene();
  Renderer renderer(testContext(), scene);
  SpriteInstance sprite;
  sprite.entity = 2;
  sprite.sprite = "TEST";
  sprite.position = {200, testing::kRoomWidth / 2, 0};
  const FrameBuffers plain = renderer.render(roomCamera(), std::span(&sprite, 1),
                                             {160, 120, kAllBuffers, Antialiasing::kNone});
  const FrameBuffers multi = renderer.render(roomCamera(), std::span(&sprite, 1),
                                             {160, 120, kAllBuffers, Antialiasing::kMultisample});
  size_t sameId = 0, blended = 0;
  for (size_t i = 0; i < plain.pixelCount(); ++i) {
    sameId += plain.ids[i] == multi.ids[i] && plain.material[i] == multi.material[i];
    REQUIRE((multi.ids[i] == 0u || multi.ids[i] == 3u));
    blended += !std::equal(&plain.color[4 * i], &plain.color[4 * i + 4], &multi.color[4 * i]);
  }
  CHECK(sameId > plain.pixelCount() * 98 / 100);
  CHECK(blended > 0);
}

TEST_CASE("a player whose log says blue or red is drawn in that hue, not in green") {
  const RenderScene scene = roomWithSuit();
  Renderer renderer(testContext(), scene);
  SpriteInstance player = spriteAhead();
  player.sprite = "SUIT";
  player.fullBright = true;  // the palette's own colours, unlit
  const FrameRequest request{160, 120, kAllBuffers, Antialiasing::kNone};
  const uint32_t id = static_cast<uint32_t>(player.entity + 1);
  for (const auto& [color, hue] : {std::pair{"blue", 240.0}, std::pair{"red", 0.0}}) {
    INFO(color);
    player.translation = translationForColor(color);
    const FrameBuffers frame = renderer.render(roomCamera(), std::span(&player, 1), request);
    CHECK(shareOfHue(frame, id, hue) > 0.95);
    CHECK(shareOfHue(frame, id, 120) == 0);
  }
  player.translation = translationForColor("green");
  const FrameBuffers green = renderer.render(roomCamera(), std::span(&player, 1), request);
  CHECK(shareOfHue(green, id, 120) > 0.95);
  CHECK(shareOfHue(green, id, 240) == 0);
}

TEST_CASE("the same frame rendered twice has the same bytes") {
  const RenderScene scene = roomScene();
  Renderer renderer(testContext(), scene);
  SpriteInstance sprite;
  sprite.sprite = "TEST";
  sprite.position = {200, 100, 0};
  const FrameBuffers a = renderer.render(roomCamera(), std::span(&sprite, 1), {160, 120});
  const FrameBuffers b = renderer.render(roomCamera(), std::span(&sprite, 1), {160, 120});
  CHECK(a.color == b.color);
  CHECK(a.depth == b.depth);
  CHECK(a.ids == b.ids);
  CHECK(a.material == b.material);
  CHECK(a.normals == b.normals);
}

}  // namespace
}  // namespace gamecomic::render
