// The director's figures: the point of view's path on the top view of the map, in its colour.
#include "director/pictures.h"

#include <cairo.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>

#include "log/player_colors.h"
#include "support/synthetic_log.h"
#include "support/test_paths.h"

namespace gamecomic::director {
namespace {

using Rgb = std::tuple<int, int, int>;

// How many pixels of the figure have each colour.
std::map<Rgb, int> coloursOf(const std::filesystem::path& png) {
  cairo_surface_t* image = cairo_image_surface_create_from_png(png.c_str());
  REQUIRE(cairo_surface_status(image) == CAIRO_STATUS_SUCCESS);
  const unsigned char* data = cairo_image_surface_get_data(image);
  const int stride = cairo_image_surface_get_stride(image);
  std::map<Rgb, int> counts;
  for (int y = 0; y < cairo_image_surface_get_height(image); ++y) {
    for (int x = 0; x < cairo_image_surface_get_width(image); ++x) {
      const unsigned char* pixel = data + y * stride + x * 4;  // B, G, R, A in memory order
      ++counts[Rgb{pixel[2], pixel[1], pixel[0]}];
    }
  }
  cairo_surface_destroy(image);
  return counts;
}

// The colour of the path of a player of that colour walking east across a 512x512 room, inside
// the one scene: the colour the path adds most pixels of to the figure without it.
Rgb pathColourOf(const std::string& colour) {
  world::World world;
  world.map.name = "MAP01";
  world.map.vertexes = {{0, 0}, {0, 512}, {512, 512}, {512, 0}};
  for (int i = 0; i < 4; ++i)
    world.map.linedefs.push_back({i, (i + 1) % 4, world::kLineBlocking, 0, 0, 0, world::kNoIndex});
  Session session;
  session.world.map = "MAP01";
  session.entities = {testing::entityAt("walker", "player", 100, 200)};
  session.entities[0].color = colour;
  Tick tick;
  tick.t = 40;
  Change walk;
  walk.entity = 0;
  walk.values = session.entities[0].initial;
  walk.values.x = 400;
  walk.mark(Attribute::kX);
  tick.changes = {walk};
  session.ticks = {tick};
  DirectingScript script;
  script.pov = "walker";
  SceneDirective scene;
  scene.end = 40;
  script.scenes = {scene};
  const auto dir = testing::scratchDir("pictures-path-" + colour);
  drawDirectingMap(dir / "path.png", world, session, script);
  session.entities[0].initial.present = false;
  session.ticks.clear();
  drawDirectingMap(dir / "no-path.png", world, session, script);

  std::map<Rgb, int> added = coloursOf(dir / "path.png");
  for (const auto& [rgb, count] : coloursOf(dir / "no-path.png")) added[rgb] -= count;
  return std::max_element(added.begin(), added.end(),
                          [](const auto& a, const auto& b) { return a.second < b.second; })
      ->first;
}

// Hue in degrees, saturation and value of a colour, as player_colors.h measures them.
std::tuple<double, double, double> hsv(const Rgb& rgb) {
  const double r = std::get<0>(rgb) / 255.0, g = std::get<1>(rgb) / 255.0,
               b = std::get<2>(rgb) / 255.0;
  const double high = std::max({r, g, b}), low = std::min({r, g, b}), range = high - low;
  double hue = 0;
  if (range > 0) {
    hue = high == r   ? 60 * std::fmod((g - b) / range + 6, 6.0)
          : high == g ? 60 * ((b - r) / range + 2)
                      : 60 * ((r - g) / range + 4);
  }
  return {hue, high > 0 ? range / high : 0, high};
}

}  // namespace

TEST_CASE("the point of view's path is drawn in its colour, each colour of the log its own") {
  std::set<Rgb> seen;
  std::map<std::string, double> lightness;
  for (const PlayerColorInfo& info : playerColors()) {
    const std::string name(info.name);
    const Rgb rgb = pathColourOf(name);
    INFO(name << ": " << std::get<0>(rgb) << ", " << std::get<1>(rgb) << ", " << std::get<2>(rgb));
    CHECK(seen.insert(rgb).second);
    const auto [hue, saturation, value] = hsv(rgb);
    lightness[name] = value;
    if (info.hue) {
      const double off = std::abs(std::fmod(hue - *info.hue + 540, 360.0) - 180);
      CHECK(off <= info.hueTolerance);
      CHECK(saturation >= info.minSaturation);
      CHECK(value < 0.96);  // not lost on the white of the figure
    }
  }
  CHECK(std::get<1>(hsv(pathColourOf("gray"))) <= 0.05);
  CHECK(lightness["white"] > lightness["gray"]);
  CHECK(lightness["white"] < 0.9);
  CHECK(pathColourOf("") == pathColourOf("green"));
}

}  // namespace gamecomic::director
