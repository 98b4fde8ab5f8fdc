// Test panels drawn with Cairo: a room in perspective, players and monsters as coloured
// shapes, and the balloons a letterer would have placed.
#include "layout/synthetic_panels.h"

#include <cairo.h>

#include <cmath>
#include <vector>

#include "core/random.h"

namespace gamecomic::testing {
namespace {

struct Figure {
  std::string id;
  double r, g, b;
  bool monster;
};

const std::vector<Figure> kFigures = {{"green", 0.18, 0.72, 0.25, false},
                                      {"blue", 0.26, 0.34, 0.85, false},
                                      {"imp", 0.62, 0.36, 0.18, true},
                                      {"demon", 0.85, 0.45, 0.55, true}};

const std::vector<std::string> kLines = {"Cover me!",
                                         "Imp on the left!",
                                         "I'm out of shells.",
                                         "Over here, by the door!",
                                         "That was close.",
                                         "Watch the lift!",
                                         "Keep moving, there are more of them!",
                                         "Got him."};

void drawRoom(cairo_t* cr, int width, int height, Rng& rng) {
  const double hue = rng.uniform(0.2, 0.6);
  cairo_pattern_t* sky = cairo_pattern_create_linear(0, 0, 0, height * 0.55);
  cairo_pattern_add_color_stop_rgb(sky, 0, 0.25 + hue * 0.3, 0.3, 0.35 + hue * 0.4);
  cairo_pattern_add_color_stop_rgb(sky, 1, 0.55, 0.5 + hue * 0.2, 0.45);
  cairo_set_source(cr, sky);
  cairo_paint(cr);
  cairo_pattern_destroy(sky);
  // Floor and two walls in perspective.
  cairo_set_source_rgb(cr, 0.36, 0.3, 0.24);
  cairo_move_to(cr, 0, height);
  cairo_line_to(cr, width * 0.3, height * 0.55);
  cairo_line_to(cr, width * 0.7, height * 0.55);
  cairo_line_to(cr, width, height);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.45, 0.42, 0.4);
  cairo_move_to(cr, 0, 0);
  cairo_line_to(cr, width * 0.3, height * 0.2);
  cairo_line_to(cr, width * 0.3, height * 0.55);
  cairo_line_to(cr, 0, height);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.4, 0.37, 0.35);
  cairo_move_to(cr, width, 0);
  cairo_line_to(cr, width * 0.7, height * 0.2);
  cairo_line_to(cr, width * 0.7, height * 0.55);
  cairo_line_to(cr, width, height);
  cairo_fill(cr);
  // A door at the back.
  cairo_set_source_rgb(cr, 0.2, 0.16, 0.12);
  cairo_rectangle(cr, width * 0.45, height * 0.3, width * 0.1, height * 0.25);
  cairo_fill(cr);
}

// A figure standing at (x, y) (its feet), size s: returns its box and head point.
PanelEntity drawFigure(cairo_t* cr, const Figure& figure, double x, double y, double s) {
  PanelEntity entity;
  entity.id = figure.id;
  cairo_set_line_width(cr, s * 0.04);
  if (figure.monster) {
    cairo_save(cr);
    cairo_translate(cr, x, y - s * 0.45);
    cairo_scale(cr, s * 0.38, s * 0.45);
    cairo_arc(cr, 0, 0, 1, 0, 2 * M_PI);
    cairo_restore(cr);
    cairo_set_source_rgb(cr, figure.r, figure.g, figure.b);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 1, 0.9, 0.1);
    cairo_arc(cr, x - s * 0.12, y - s * 0.6, s * 0.05, 0, 2 * M_PI);
    cairo_arc(cr, x + s * 0.12, y - s * 0.6, s * 0.05, 0, 2 * M_PI);
    cairo_fill(cr);
    entity.box = Rect{x - s * 0.4, y - s * 0.92, s * 0.8, s * 0.92};
    entity.head = Point{x, y - s * 0.7};
  } else {
    cairo_set_source_rgb(cr, figure.r, figure.g, figure.b);
    cairo_rectangle(cr, x - s * 0.18, y - s * 0.75, s * 0.36, s * 0.45);
    cairo_rectangle(cr, x - s * 0.16, y - s * 0.3, s * 0.12, s * 0.3);
    cairo_rectangle(cr, x + s * 0.04, y - s * 0.3, s * 0.12, s * 0.3);
    cairo_fill(cr);
    cairo_arc(cr, x, y - s * 0.86, s * 0.12, 0, 2 * M_PI);
    cairo_set_source_rgb(cr, 0.95, 0.8, 0.65);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.32);  // the gun
    cairo_rectangle(cr, x + s * 0.12, y - s * 0.6, s * 0.3, s * 0.07);
    cairo_fill(cr);
    entity.box = Rect{x - s * 0.2, y - s, s * 0.62, s};
    entity.head = Point{x, y - s * 0.86};
  }
  return entity;
}

}  // namespace

Panel makePanel(const std::string& id, PanelType type, int width, int height) {
  Panel panel;
  panel.id = id;
  panel.image = id + ".png";
  panel.width = width;
  panel.height = height;
  panel.type = type;
  panel.description = "Panel " + id;
  return panel;
}

PanelSet makeSyntheticPanels(const std::filesystem::path& dir,
                             const SyntheticPanelsOptions& options) {
  std::filesystem::create_directories(dir);
  Rng rng(options.seed);
  PanelSet set;
  const std::string hostile =
      options.hostileText ? " <script>alert('x')</script> (a \\ b) & \"q\"" : "";
  set.title = (options.levelName.empty() ? "Green in MAP01" : "Green in the " + options.levelName) +
              hostile;
  set.session = "session.xml";
  set.map = "MAP01";
  set.levelName = options.levelName;
  set.pov = "green";
  set.povName = "Green" + hostile;
  set.levelOfDetail = 2;
  set.style = "cartoon";
  set.date = "2026-03-14T15:09:26";
  for (const Figure& figure : kFigures) {
    const std::string name = figure.monster         ? figure.id
                             : figure.id == "green" ? set.povName
                                                    : "Blue";
    set.cast.push_back({figure.id, figure.monster ? "monster" : "player", name});
  }
  const std::vector<std::string> places = {"the courtyard", "the hangar", "the nukage pit",
                                           "the armory"};
  for (int s = 0; s < options.scenes; ++s) {
    PanelScene scene;
    scene.zone = places[static_cast<size_t>(s) % places.size()];
    scene.title = "In " + scene.zone + (options.hostileText ? hostile : "");
    scene.startTick = s * 1000;
    scene.endTick = s * 1000 + 900;
    set.scenes.push_back(scene);
  }

  const int w = options.width;
  const int h = options.height;
  for (int i = 0; i < options.panels; ++i) {
    const int scene =
        std::min(options.scenes - 1, i * options.scenes / std::max(1, options.panels));
    const bool opensScene =
        i == 0 || std::min(options.scenes - 1, (i - 1) * options.scenes / options.panels) != scene;
    char id[16];
    std::snprintf(id, sizeof id, "p%04d", i + 1);
    Panel panel = makePanel(id, PanelType::kNeutral, w, h);
    panel.scene = scene;
    panel.tick = scene * 1000 + i * 10;
    panel.mainEntity = "green";

    // Types as a director would hint them: exposition B, action-to-action S pairs, talk F.
    const int beat = i % 7;
    if (opensScene || beat == 3) {
      panel.type = PanelType::kBig;
    } else if (beat == 1 || beat == 2) {
      panel.type = PanelType::kSmall;
    } else if (beat == 5) {
      panel.type = PanelType::kFixed;
    }

    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    cairo_t* cr = cairo_create(surface);
    drawRoom(cr, w, h, rng);
    const int count =
        panel.type == PanelType::kBig ? 3 : 1 + static_cast<int>(rng.uniformInt(0, 1));
    Rect foreground;
    for (int f = 0; f < count; ++f) {
      const Figure& figure = kFigures[static_cast<size_t>((i + f) % kFigures.size())];
      const double size = h * rng.uniform(0.35, 0.55);
      const double x = w * rng.uniform(0.2, 0.8);
      const double y = h * rng.uniform(0.75, 0.95);
      PanelEntity entity = drawFigure(cr, figure, x, y, size);
      if (foreground.empty()) {
        foreground = entity.box;
      } else {
        const double x0 = std::min(foreground.x, entity.box.x),
                     y0 = std::min(foreground.y, entity.box.y);
        const double x1 = std::max(foreground.right(), entity.box.right());
        const double y1 = std::max(foreground.bottom(), entity.box.bottom());
        foreground = Rect{x0, y0, x1 - x0, y1 - y0};
      }
      panel.entities.push_back(entity);
    }
    panel.foreground = Rect{std::max(0.0, foreground.x), std::max(0.0, foreground.y),
                            std::min(double(w), foreground.right()) - std::max(0.0, foreground.x),
                            std::min(double(h), foreground.bottom()) - std::max(0.0, foreground.y)};
    cairo_destroy(cr);
    cairo_surface_write_to_png(surface, (dir / panel.image).c_str());
    cairo_surface_destroy(surface);

    panel.description = kFigures[static_cast<size_t>(i % kFigures.size())].id + " " +
                        (panel.type == PanelType::kSmall ? "fires" : "looks around") + " in " +
                        set.scenes[static_cast<size_t>(scene)].zone +
                        (options.hostileText ? hostile : "");
    const PanelEntity& speaker = panel.entities.front();
    if (panel.type == PanelType::kFixed) {
      // A balloon beside the speaker's head, toward the middle of the image, with a tail.
      Balloon balloon;
      const size_t line = static_cast<size_t>(i) % kLines.size();
      balloon.text = kLines[line] + hostile;
      balloon.kind = line % 4 == 1   ? BalloonKind::kShout
                     : line % 4 == 3 ? BalloonKind::kWhisper
                                     : BalloonKind::kSpeech;
      if (i % 3 == 0) balloon.kind = BalloonKind::kThought;
      balloon.speaker = speaker.id;
      const double bw = w * 0.36, bh = h * 0.22;
      const double bx = speaker.head.x < w / 2.0 ? std::min(speaker.head.x + w * 0.06, w - bw - 8.0)
                                                 : std::max(8.0, speaker.head.x - w * 0.06 - bw);
      balloon.box = Rect{bx, 12, bw, bh};
      balloon.tail = speaker.head;
      panel.balloons.push_back(balloon);
    }
    if (opensScene) {
      Balloon caption;
      caption.kind = BalloonKind::kCaption;
      caption.text = "Meanwhile, in " + set.scenes[static_cast<size_t>(scene)].zone + "...";
      caption.box = Rect{10, 10, w * 0.42, h * 0.12};
      panel.balloons.push_back(caption);
    }
    if (panel.type == PanelType::kSmall && i % 2 == 1) {
      Balloon sound;
      sound.kind = BalloonKind::kSound;
      sound.text = i % 4 == 1 ? "Blam!" : "Kra-koom!";
      sound.box = Rect{w * 0.55, h * 0.08, w * 0.35, h * 0.2};
      panel.balloons.push_back(sound);
    }
    set.panels.push_back(std::move(panel));
  }
  writePanelSet(set, dir / "panels.xml");
  return set;
}

}  // namespace gamecomic::testing
