// Stylization: deterministic, the masks match the id buffer, and the styles do what they say.
#include "stylize/stylize.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <stdexcept>

#include "core/error.h"
#include "core/strict_toml.h"
#include "core/style_sheet.h"
#include "stylize/synthetic_frame.h"
#include "support/test_paths.h"

using namespace gamecomic;
using namespace gamecomic::stylize;

namespace {

const FrameBuffers& frame() {
  static const FrameBuffers buffers = testing::syntheticFrame(320, 240);
  return buffers;
}

// Share of pixels whose colour is exactly that of their right neighbour: near 1 for flat
// fills, low for textured screenshots.
double flatShare(const cv::Mat& bgr) {
  long long same = 0, all = 0;
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x + 1 < bgr.cols; ++x) {
      same += bgr.at<cv::Vec3b>(y, x) == bgr.at<cv::Vec3b>(y, x + 1);
      ++all;
    }
  }
  return static_cast<double>(same) / all;
}

bool samePixels(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

// The synthetic frame as a dark room shows it: every colour a quarter as bright.
const FrameBuffers& darkFrame() {
  static const FrameBuffers buffers = [] {
    FrameBuffers dark = testing::syntheticFrame(320, 240);
    for (size_t i = 0; i < dark.color.size(); ++i)
      if (i % 4 != 3) dark.color[i] = static_cast<uint8_t>(dark.color[i] / 8);
    return dark;
  }();
  return buffers;
}

// Mean luminance of the pixels of the entities (subjects) or of the rest.
double meanLuminanceOf(const cv::Mat& bgr, const FrameBuffers& buffers, bool subjects) {
  const cv::Mat mask = foregroundMask(buffers);
  cv::Mat where;
  if (subjects)
    where = mask;
  else
    cv::bitwise_not(mask, where);
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  return cv::mean(grey, where)[0] / 255;
}

double luminanceSpread(const cv::Mat& bgr) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::Scalar mean, deviation;
  cv::meanStdDev(grey, mean, deviation);
  return deviation[0] / 255;
}

}  // namespace

TEST_CASE("the cartoon style gives the same pixels on every run") {
  StylizeOptions options;
  options.style = Style::kCartoon;
  const cv::Mat first = stylizePanel(frame(), options);
  // Something else drawing from OpenCV's generator in between must not matter.
  cv::theRNG().next();
  const cv::Mat second = stylizePanel(frame(), options);
  REQUIRE(first.type() == CV_8UC3);
  REQUIRE(first.cols == 320);
  REQUIRE(first.rows == 240);
  CHECK(samePixels(first, second));
}

TEST_CASE("the focus style gives the same pixels on every run") {
  StylizeOptions options;
  options.style = Style::kFocus;
  CHECK(samePixels(stylizePanel(frame(), options), stylizePanel(frame(), options)));
}

TEST_CASE("stylizing leaves OpenCV's random generator as it found it") {
  cv::theRNG().state = 12345;
  stylizePanel(frame(), StylizeOptions{});
  CHECK(cv::theRNG().state == 12345);
}

TEST_CASE("the foreground mask is set exactly where the id buffer names an entity") {
  const cv::Mat mask = foregroundMask(frame());
  const cv::Mat ids = entityIds(frame());
  REQUIRE(mask.type() == CV_8U);
  REQUIRE(ids.type() == CV_32S);
  int entityPixels = 0;
  bool matches = true;
  for (int y = 0; y < mask.rows; ++y) {
    for (int x = 0; x < mask.cols; ++x) {
      const uint32_t id = frame().ids[static_cast<size_t>(y) * frame().width + x];
      matches = matches && (mask.at<uint8_t>(y, x) == (id != 0 ? 255 : 0)) &&
                ids.at<int32_t>(y, x) == static_cast<int32_t>(id);
      entityPixels += id != 0;
    }
  }
  CHECK(matches);
  CHECK(entityPixels > 500);  // the synthetic frame does show its entities
}

TEST_CASE("the cartoon style flattens the picture into flat fills") {
  const cv::Mat original = colorImage(frame());
  const cv::Mat cartoon = stylizePanel(frame(), StylizeOptions{});
  INFO("flat share: cartoon " << flatShare(cartoon) << ", original " << flatShare(original));
  CHECK(flatShare(cartoon) > 0.6);
  CHECK(flatShare(cartoon) > 2 * flatShare(original));
}

TEST_CASE("the focus style leaves the background without colour and the foreground in colour") {
  StylizeOptions options;
  options.style = Style::kFocus;
  const cv::Mat focus = stylizePanel(frame(), options);
  int colouredBackground = 0, background = 0, colouredForeground = 0, foreground = 0;
  for (int y = 0; y < focus.rows; ++y) {
    for (int x = 0; x < focus.cols; ++x) {
      const cv::Vec3b c = focus.at<cv::Vec3b>(y, x);
      const int spread = std::max({c[0], c[1], c[2]}) - std::min({c[0], c[1], c[2]});
      // Ink is a warm near-black; a few levels of spread are ink, not colour.
      const bool coloured = spread > 12;
      if (frame().ids[static_cast<size_t>(y) * frame().width + x] != 0) {
        ++foreground;
        colouredForeground += coloured;
      } else {
        ++background;
        colouredBackground += coloured;
      }
    }
  }
  CHECK(colouredBackground < background / 100);
  CHECK(colouredForeground > foreground / 2);
}

TEST_CASE("entities are outlined in dark ink") {
  const cv::Mat cartoon = stylizePanel(frame(), StylizeOptions{});
  // Pixels of an entity next to the world: the silhouette.
  int border = 0, dark = 0;
  for (int y = 1; y < frame().height - 1; ++y) {
    for (int x = 1; x < frame().width - 1; ++x) {
      const size_t i = static_cast<size_t>(y) * frame().width + x;
      if (frame().ids[i] == 0) continue;
      if (frame().ids[i - 1] != 0 && frame().ids[i + 1] != 0 &&
          frame().ids[i - frame().width] != 0 && frame().ids[i + frame().width] != 0) {
        continue;
      }
      ++border;
      const cv::Vec3b c = cartoon.at<cv::Vec3b>(y, x);
      dark += (c[0] + c[1] + c[2]) < 3 * 80;
    }
  }
  REQUIRE(border > 50);
  CHECK(dark > border * 8 / 10);
}

TEST_CASE("a dark picture is lifted to lift-darks, its subjects more than its background") {
  StylizeOptions off;
  off.liftDarks = 0;
  const StylizeOptions on;
  const cv::Mat dark = stylizePanel(darkFrame(), off);
  const cv::Mat lifted = stylizePanel(darkFrame(), on);
  INFO("dark " << meanLuminance(dark) << ", lifted " << meanLuminance(lifted));
  REQUIRE(meanLuminance(dark) < 0.18);
  CHECK(meanLuminance(lifted) >= on.liftDarks - 0.005);
  CHECK(meanLuminance(lifted) < on.liftDarks + 0.03);  // night stays night
  const double subjectGain =
      meanLuminanceOf(lifted, darkFrame(), true) - meanLuminanceOf(dark, darkFrame(), true);
  const double backgroundGain =
      meanLuminanceOf(lifted, darkFrame(), false) - meanLuminanceOf(dark, darkFrame(), false);
  INFO("gains: subjects " << subjectGain << ", background " << backgroundGain);
  CHECK(backgroundGain > 0);
  CHECK(subjectGain > backgroundGain);
  // The figures, darker than the room before, stand out of it lighter.
  REQUIRE(meanLuminanceOf(dark, darkFrame(), true) < meanLuminanceOf(dark, darkFrame(), false));
  CHECK(meanLuminanceOf(lifted, darkFrame(), true) > meanLuminanceOf(lifted, darkFrame(), false));
  CHECK(luminanceSpread(lifted) > luminanceSpread(dark));  // contrast kept, not flattened
}

TEST_CASE("a bright picture is left as it was, bit for bit") {
  StylizeOptions off;
  off.liftDarks = 0;
  const cv::Mat plain = stylizePanel(frame(), off);
  REQUIRE(meanLuminance(plain) > StylizeOptions{}.liftDarks);
  REQUIRE(meanLuminanceOf(plain, frame(), true) > StylizeOptions{}.liftDarks);
  CHECK(samePixels(stylizePanel(frame(), StylizeOptions{}), plain));
}

TEST_CASE("a wall edge with no colour change still gets a line from the normals") {
  // Two walls meeting at a right angle, both the same flat grey: only the normals tell.
  FrameBuffers buffers;
  buffers.width = 64;
  buffers.height = 32;
  const size_t count = buffers.pixelCount();
  buffers.color.assign(4 * count, 150);
  buffers.depth.assign(count, 100);
  buffers.ids.assign(count, 0);
  buffers.material.assign(count, static_cast<uint8_t>(Material::kWall));
  buffers.normals.assign(3 * count, 0);
  for (size_t i = 0; i < count; ++i) {
    const bool left = static_cast<int>(i % buffers.width) < 32;
    buffers.normals[3 * i + (left ? 0 : 2)] = 1;
  }
  StylizeOptions options;
  options.strokeWeight = 0;
  const cv::Mat panel = stylizePanel(buffers, options);
  const cv::Vec3b edge = panel.at<cv::Vec3b>(16, 31);
  const cv::Vec3b away = panel.at<cv::Vec3b>(16, 10);
  CHECK(edge[1] + 60 < away[1]);
}

TEST_CASE("frame buffers of mismatched sizes are refused") {
  FrameBuffers buffers = frame();
  buffers.depth.pop_back();
  CHECK_THROWS_AS(stylizePanel(buffers, StylizeOptions{}), std::invalid_argument);
}

TEST_CASE("the stylize section of a style sheet sets the options") {
  TomlDocument doc = TomlDocument::parse(
      "style = \"focus\"\nforeground-clusters = 6\nsilhouette-width = 5.5\nlift-darks = 0\n",
      "style.toml");
  StrictTable table = doc.root();
  const StylizeOptions options = readStylizeOptions(table);
  table.finish();
  CHECK(options.style == Style::kFocus);
  CHECK(options.foregroundClusters == 6);
  CHECK(options.silhouetteWidth == 5.5);
  CHECK(options.liftDarks == 0);
  CHECK(options.colorRadius == StylizeOptions{}.colorRadius);
}

TEST_CASE("an out-of-range stylize value is an error at its line") {
  TomlDocument doc = TomlDocument::parse("seed = 3\nwork-scale = 7\n", "style.toml");
  StrictTable table = doc.root();
  try {
    readStylizeOptions(table);
    FAIL("no error");
  } catch (const InputError& error) {
    CHECK(error.loc().file == "style.toml");
    CHECK(error.loc().line == 2);
  }
}

TEST_CASE("an unknown stylize style is an error naming the word") {
  TomlDocument doc = TomlDocument::parse("style = \"cartoonish\"\n", "style.toml");
  StrictTable table = doc.root();
  CHECK_THROWS_WITH(readStylizeOptions(table), Catch::Contains("cartoonish"));
}

TEST_CASE("every shipped style sheet's stylize section is read without a stray key") {
  for (const std::string name : {"classic", "manga", "a4", "web"}) {
    INFO(name);
    const StyleSheet sheet = StyleSheet::load(name, {testing::sourceDir() / "styles"});
    StrictTable table = sheet.section("stylize");
    readStylizeOptions(table);
    CHECK_NOTHROW(table.finish());
  }
}

TEST_CASE("a shot is drawn as streaks from the gun to a burst where it hits") {
  cv::Mat panel(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
  ActionLine line;
  line.fromX = 0.1, line.fromY = 0.5, line.toX = 0.9, line.toY = 0.5;
  drawActionLines(panel, {line}, 320 / 1024.0, cv::Scalar(24, 20, 22));
  auto bright = [&](double x, double y) {
    const cv::Vec3b p = panel.at<cv::Vec3b>(static_cast<int>(y * 240), static_cast<int>(x * 320));
    return p[2] > 200 && p[1] > 150;  // the tracer's and the burst's yellows
  };
  CHECK(bright(0.5, 0.5));                                       // along the line
  CHECK(bright(0.9, 0.5));                                       // the burst
  CHECK_FALSE(bright(0.5, 0.3));                                 // the picture away from it
  CHECK(panel.at<cv::Vec3b>(72, 160) == cv::Vec3b(90, 90, 90));  // untouched
  CHECK(panel.at<cv::Vec3b>(120, 30) == cv::Vec3b(90, 90, 90));  // a gap at the gun, its flash

  SECTION("a shotgun's spread is a fan of streaks, apart at the hit and together at the gun") {
    cv::Mat spread(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
    line.streaks = 3;
    line.burst = 6;
    drawActionLines(spread, {line}, 1.0, cv::Scalar(24, 20, 22));
    auto rowsLit = [&](int x) {
      int runs = 0;
      bool lit = false;
      for (int y = 60; y < 180; ++y) {
        const cv::Vec3b p = spread.at<cv::Vec3b>(y, x);
        const bool now = p[2] > 200 && p[1] > 150;
        runs += now && !lit;
        lit = now;
      }
      return runs;
    };
    CHECK(rowsLit(250) == 3);  // three streaks near the hit
    CHECK(rowsLit(70) == 1);   // one near the gun
  }

  SECTION("the same lines give the same pixels") {
    cv::Mat again(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
    drawActionLines(again, {line}, 320 / 1024.0, cv::Scalar(24, 20, 22));
    CHECK(samePixels(again, panel));
  }
}

TEST_CASE("a player drawn in its colour stays in it when its sprite has little of it") {
  // A marine falling is mostly grey armour: its colour's hue is painted on the grey.
  testing::SyntheticEntity grey;
  grey.r = grey.g = grey.b = 128;
  const FrameBuffers buffers = testing::syntheticFrame(320, 240, {grey});
  StylizeOptions options;
  options.characterHues = {{1, 220.0}};  // blue
  const cv::Mat panel = stylizePanel(buffers, options);
  const cv::Mat mask = foregroundMask(buffers);
  cv::Mat hsv;
  cv::cvtColor(panel, hsv, cv::COLOR_BGR2HSV_FULL);
  int inHue = 0, all = 0;
  for (int y = 0; y < panel.rows; ++y) {
    for (int x = 0; x < panel.cols; ++x) {
      if (!mask.at<uint8_t>(y, x)) continue;
      const cv::Vec3b h = hsv.at<cv::Vec3b>(y, x);
      const double degrees = h[0] * 360.0 / 256.0;
      inHue += h[1] > 0.4 * 255 && std::fabs(degrees - 220) < 30;
      ++all;
    }
  }
  REQUIRE(all > 0);
  CHECK(inHue > all / 5);
  // Not a player: the same grey stays grey.
  StylizeOptions plain;
  cv::cvtColor(stylizePanel(buffers, plain), hsv, cv::COLOR_BGR2HSV_FULL);
  int coloured = 0;
  for (int y = 0; y < panel.rows; ++y)
    for (int x = 0; x < panel.cols; ++x)
      coloured += mask.at<uint8_t>(y, x) && hsv.at<cv::Vec3b>(y, x)[1] > 0.4 * 255;
  CHECK(coloured < all / 20);
}

TEST_CASE("the one a shot hits is lit around its outline, the rest of the picture left alone") {
  cv::Mat panel(100, 100, CV_8UC3, cv::Scalar(40, 40, 40));
  cv::Mat ids(100, 100, CV_32S, cv::Scalar(0));
  ids(cv::Rect(40, 40, 20, 20)).setTo(3);
  ActionLine line;
  line.target = 3;
  glowAroundTargets(panel, ids, {line}, 1.0);
  CHECK(panel.at<cv::Vec3b>(50, 61)[2] > 150);                  // just outside the figure
  CHECK(panel.at<cv::Vec3b>(50, 50) == cv::Vec3b(40, 40, 40));  // the figure itself
  CHECK(panel.at<cv::Vec3b>(5, 5) == cv::Vec3b(40, 40, 40));    // far from it
}

TEST_CASE("a gun far outside the picture still draws its line, and a hit far off it none") {
  cv::Mat panel(120, 160, CV_8UC3, cv::Scalar(90, 90, 90));
  ActionLine far;
  far.fromX = -1e12, far.fromY = 0.5, far.toX = 0.8, far.toY = 0.5;
  drawActionLines(panel, {far}, 0.5, cv::Scalar(24, 20, 22));
  const cv::Vec3b along = panel.at<cv::Vec3b>(60, 40);
  CHECK((along[2] > 200 && along[1] > 150));
  cv::Mat untouched(120, 160, CV_8UC3, cv::Scalar(90, 90, 90));
  ActionLine off;
  off.fromX = 0.5, off.fromY = 0.5, off.toX = 1e9, off.toY = -1e9;
  drawActionLines(untouched, {off}, 0.5, cv::Scalar(24, 20, 22));
  CHECK(cv::countNonZero(untouched.reshape(1) != 90) == 0);
}
