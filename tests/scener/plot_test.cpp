// The paper's Figure 3 for a story: SVG or PNG by the file's extension.
#include "scener/plot.h"

#include <cairo.h>

#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "planted.h"
#include "scener/scener.h"
#include "support/test_paths.h"

using namespace gamecomic;
using namespace gamecomic::scener;

namespace {

ScenedStory plantedStory() {
  const Session session = testing::plantedFights().session;
  const Profile profile = defaultProfile();
  return sceneStory(session, buildInteractionScript(session, profile, 0), profile,
                    {.pov = "green", .logPath = "planted.xml"});
}

}  // namespace

TEST_CASE("the plot is a PNG with the curves drawn on it") {
  const auto dir = testing::scratchDir("scener-plot");
  plotStory(plantedStory(), dir / "story.png");
  cairo_surface_t* image = cairo_image_surface_create_from_png((dir / "story.png").c_str());
  REQUIRE(cairo_surface_status(image) == CAIRO_STATUS_SUCCESS);
  const int width = cairo_image_surface_get_width(image);
  const int height = cairo_image_surface_get_height(image);
  CHECK(width == 1200);
  CHECK(height == 960);
  // The smoothed l of panel (c) is drawn in purple; h of panel (b) in green.
  long purple = 0, green = 0;
  const unsigned char* data = cairo_image_surface_get_data(image);
  for (int y = 0; y < height; ++y) {
    const auto* row =
        reinterpret_cast<const uint32_t*>(data + y * cairo_image_surface_get_stride(image));
    for (int x = 0; x < width; ++x) {
      const int r = (row[x] >> 16) & 0xff, g = (row[x] >> 8) & 0xff, b = row[x] & 0xff;
      if (r > 120 && r < 160 && g < 70 && b > 130 && b < 170) ++purple;
      if (r < 40 && g > 110 && g < 140 && b < 80) ++green;
    }
  }
  cairo_surface_destroy(image);
  CHECK(purple > 500);
  CHECK(green > 500);
}

TEST_CASE("the plot is an SVG for a .svg file, and nothing else is drawn") {
  const auto dir = testing::scratchDir("scener-plot-svg");
  const ScenedStory story = plantedStory();
  plotStory(story, dir / "story.svg");
  const std::string svg = readWholeFile(dir / "story.svg");
  CHECK(svg.find("<svg") != std::string::npos);
  CHECK(svg.find("width=\"1200pt\"") != std::string::npos);
  CHECK_THROWS_AS(plotStory(story, dir / "story.pdf"), UsageError);
  CHECK_FALSE(std::filesystem::exists(dir / "story.pdf"));
}
