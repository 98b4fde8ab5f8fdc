// The test room against its golden picture, with a tolerance: llvmpipe and GPU drivers may
// differ in the last bit of a blended edge, never in what is drawn. On a mismatch the test
// writes expected, actual and difference pictures next to each other in its scratch folder.
// GAMECOMIC_UPDATE_GOLDEN=1 rewrites the golden picture instead.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "render/png_output.h"
#include "render/renderer.h"
#include "render/test_scene.h"
#include "support/test_paths.h"

namespace gamecomic::render {
namespace {

constexpr double kMaxMeanDifference = 1.0;   // per channel, 0..255
constexpr double kMaxFarPixelShare = 0.005;  // pixels off by more than kFarDifference
constexpr int kFarDifference = 48;

RgbaImage toImage(const FrameBuffers& frame) {
  RgbaImage image;
  image.width = frame.width;
  image.height = frame.height;
  image.rgba = frame.color;
  return image;
}

TEST_CASE("the test room matches its golden picture within the tolerance") {
  const RenderScene scene = testing::roomScene();
  Renderer renderer(testing::testContext(), scene);
  Camera camera;
  camera.position = {40, 60, 50};
  camera.yaw = 20;
  camera.pitch = 12;
  SpriteInstance sprites[2];
  sprites[0].entity = 0;
  sprites[0].sprite = "TEST";
  sprites[0].position = {220, 120, 0};
  sprites[0].angle = 200;
  sprites[1].entity = 1;
  sprites[1].sprite = "TEST";
  sprites[1].frame = 'B';
  sprites[1].position = {330, 200, 0};
  sprites[1].angle = 290;
  const RgbaImage actual = toImage(renderer.render(camera, sprites, {160, 120}));

  const auto golden = gamecomic::testing::sourceDir() / "tests/render/golden/room_160x120.png";
  if (const char* update = std::getenv("GAMECOMIC_UPDATE_GOLDEN");
      update && std::string(update) == "1") {
    writeRgbaPng(golden, actual);
    WARN("rewrote " << golden.string());
  }
  const RgbaImage expected = readPng(golden);
  REQUIRE(expected.width == actual.width);
  REQUIRE(expected.height == actual.height);

  RgbaImage difference = actual;
  double total = 0;
  size_t far = 0;
  for (size_t i = 0; i < actual.rgba.size(); i += 4) {
    int worst = 0;
    for (size_t c = 0; c < 3; ++c) {
      const int d = std::abs(int(actual.rgba[i + c]) - int(expected.rgba[i + c]));
      total += d;
      worst = std::max(worst, d);
      difference.rgba[i + c] = static_cast<uint8_t>(std::min(255, d * 4));
    }
    difference.rgba[i + 3] = 255;
    far += worst > kFarDifference;
  }
  const double pixels = static_cast<double>(actual.rgba.size() / 4);
  const double mean = total / (pixels * 3);
  const double farShare = static_cast<double>(far) / pixels;
  if (mean > kMaxMeanDifference || farShare > kMaxFarPixelShare) {
    const auto dir = gamecomic::testing::scratchDir("render-golden");
    writeRgbaPng(dir / "expected.png", expected);
    writeRgbaPng(dir / "actual.png", actual);
    writeRgbaPng(dir / "difference.png", difference);
    FAIL_CHECK("the picture differs from " << golden.string() << ": mean difference " << mean
                                           << ", share of far pixels " << farShare << "; see "
                                           << dir.string());
  }
}

}  // namespace
}  // namespace gamecomic::render
