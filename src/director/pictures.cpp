#include "director/pictures.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/math.h"
#include "core/svg_ids.h"
#include "log/player_colors.h"
#include "log/replay.h"

namespace gamecomic::director {
namespace {

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void finishSurface(cairo_surface_t* surface, bool png, std::string& bytes,
                   const std::filesystem::path& path) {
  if (png) cairo_surface_write_to_png_stream(surface, appendBytes, &bytes);
  cairo_surface_finish(surface);
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot draw " + path.string() + ": " +
                             cairo_status_to_string(status));
  writeFileAtomically(path, png ? bytes : canonicalSvgIds(bytes));
}

// The colours of the log's players (log/player_colors.h), for the path, dark enough to read on
// the white of the figure: yellow golden, white a light grey. No colour, or one unknown, is green.
void setPlayerColour(cairo_t* cr, const std::string& colour) {
  struct Rgb {
    double r, g, b;
  };
  const Rgb rgb = [&]() -> Rgb {
    switch (playerColorNamed(colour).value_or(PlayerColor::kGreen)) {
      case PlayerColor::kGreen:
        break;
      case PlayerColor::kIndigo:
        return {0.3, 0.2, 0.55};
      case PlayerColor::kBrown:
        return {0.55, 0.35, 0.15};
      case PlayerColor::kRed:
        return {0.85, 0.15, 0.1};
      case PlayerColor::kBlue:
        return {0.15, 0.2, 0.9};
      case PlayerColor::kGray:
        return {0.45, 0.45, 0.45};
      case PlayerColor::kYellow:
        return {0.85, 0.7, 0};
      case PlayerColor::kOrange:
        return {0.95, 0.5, 0.05};
      case PlayerColor::kWhite:
        return {0.85, 0.85, 0.85};
    }
    return {0.1, 0.65, 0.2};
  }();
  cairo_set_source_rgb(cr, rgb.r, rgb.g, rgb.b);
}

}  // namespace

void drawDirectingMap(const std::filesystem::path& path, const world::World& world,
                      const Session& session, const DirectingScript& script) {
  const std::string extension = path.extension().string();
  if (extension != ".svg" && extension != ".png")
    throw UsageError("the map picture " + path.string() + " must end in .svg or .png");
  const world::Map& map = world.map;
  double minX = 1e300, minY = 1e300, maxX = -1e300, maxY = -1e300;
  for (const world::Vertex& v : map.vertexes) {
    minX = std::min(minX, v.x), maxX = std::max(maxX, v.x);
    minY = std::min(minY, v.y), maxY = std::max(maxY, v.y);
  }
  if (map.vertexes.empty()) minX = minY = 0, maxX = maxY = 1;
  const double margin = 24, longest = 1400;
  const double scale = longest / std::max({maxX - minX, maxY - minY, 1.0});
  const double width = std::ceil((maxX - minX) * scale + 2 * margin);
  const double height = std::ceil((maxY - minY) * scale + 2 * margin + 24);
  auto toX = [&](double x) { return margin + (x - minX) * scale; };
  auto toY = [&](double y) { return margin + 24 + (maxY - y) * scale; };

  std::string bytes;
  const bool png = extension == ".png";
  cairo_surface_t* surface =
      png ? cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(width),
                                       static_cast<int>(height))
          : cairo_svg_surface_create_for_stream(appendBytes, &bytes, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  // The map: walls black, openings between sectors light grey.
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (bool twoSided : {true, false}) {
    for (const world::Linedef& line : map.linedefs) {
      if ((line.back != world::kNoIndex) != twoSided) continue;
      if (line.flags & world::kLineNeverOnMap) continue;
      const world::Vertex& a = map.vertexes[static_cast<size_t>(line.v1)];
      const world::Vertex& b = map.vertexes[static_cast<size_t>(line.v2)];
      cairo_move_to(cr, toX(a.x), toY(a.y));
      cairo_line_to(cr, toX(b.x), toY(b.y));
    }
    if (twoSided) {
      cairo_set_source_rgb(cr, 0.78, 0.78, 0.78);
      cairo_set_line_width(cr, 0.8);
    } else {
      cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      cairo_set_line_width(cr, 1.6);
    }
    cairo_stroke(cr);
  }

  // The point of view's path, thicker inside the directed scenes.
  const int pov = session.findEntity(script.pov);
  if (pov >= 0) {
    const Replay replay(session);
    std::vector<EntityState> state;
    auto inScene = [&](int tick) {
      for (const SceneDirective& scene : script.scenes)
        if (tick >= scene.start && tick <= scene.end) return true;
      return false;
    };
    for (bool scenes : {false, true}) {
      bool drawing = false;
      for (int tick = 0; tick <= session.lastTick(); tick += 4) {
        replay.stateAt(tick, state);
        const EntityState& s = state[static_cast<size_t>(pov)];
        if (!s.present || (scenes && !inScene(tick))) {
          drawing = false;
          continue;
        }
        if (drawing)
          cairo_line_to(cr, toX(s.x), toY(s.y));
        else
          cairo_move_to(cr, toX(s.x), toY(s.y));
        drawing = true;
      }
      setPlayerColour(cr, session.entities[static_cast<size_t>(pov)].color);
      if (!scenes) cairo_set_source_rgba(cr, 0.5, 0.5, 0.5, 0.6);
      cairo_set_line_width(cr, scenes ? 3.0 : 1.2);
      cairo_stroke(cr);
    }
  }

  // The cameras: a wedge of each one's horizontal field of view, pointing where it looks.
  int number = 0;
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 9);
  for (const SceneDirective& scene : script.scenes) {
    for (const FrameDirective& frame : scene.frames) {
      ++number;
      if (!frame.camera) continue;
      const CameraPose& camera = *frame.camera;
      const double x = toX(camera.x), y = toY(camera.y);
      const double half = std::atan(4.0 / 3.0 * 1.2 * std::tan(radians(camera.fov) / 2));
      const double yaw = radians(camera.yaw), size = 16;
      cairo_move_to(cr, x, y);
      cairo_line_to(cr, x + size * std::cos(yaw - half), y - size * std::sin(yaw - half));
      cairo_line_to(cr, x + size * std::cos(yaw + half), y - size * std::sin(yaw + half));
      cairo_close_path(cr);
      if (frame.shot == Shot::kFirstPerson)
        cairo_set_source_rgba(cr, 0.9, 0.5, 0.0, 0.55);
      else
        cairo_set_source_rgba(cr, 0.1, 0.55, 0.15, 0.45);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 0.05, 0.3, 0.05);
      cairo_set_line_width(cr, 0.8);
      cairo_stroke(cr);
      cairo_move_to(cr, x + 3, y + 10);
      cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
      cairo_show_text(cr, std::to_string(number).c_str());
    }
  }
  cairo_set_font_size(cr, 14);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, margin, margin + 4);
  const std::string title = map.name + ": the path of " + script.pov + " and the cameras of its " +
                            std::to_string(script.frameCount()) + " frames";
  cairo_show_text(cr, title.c_str());
  cairo_destroy(cr);
  finishSurface(surface, png, bytes, path);
}

void drawCandidateSheet(const std::filesystem::path& path, CameraSolver& solver,
                        const FrameDirective& frame, const CameraSolution& solution) {
  if (path.extension() != ".png")
    throw UsageError("the candidates picture " + path.string() + " must end in .png");
  const int w = solver.config().scoreWidth, h = solver.config().scoreHeight;
  const int count = static_cast<int>(solution.candidates.size());
  const int columns = std::min(count, 6), rows = (count + columns - 1) / columns;
  const int pad = 6, label = 14, header = 22;
  const int width = columns * (w + pad) + pad, height = header + rows * (h + label + pad) + pad;
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 12);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, pad, 15);
  const std::string title = "tick " + std::to_string(frame.tick) + ", " + shotName(frame.shot) +
                            " of " + (frame.main.empty() ? std::string("a point") : frame.main) +
                            ": " + frame.description;
  cairo_show_text(cr, title.c_str());

  const int hidden =
      frame.shot == Shot::kFirstPerson ? solver.session().findEntity(frame.main) : -1;
  FrameRequest request;
  request.width = w;
  request.height = h;
  request.buffers = kColorBuffer;
  request.antialiasing = Antialiasing::kNone;
  cairo_set_font_size(cr, 10);
  for (int i = 0; i < count; ++i) {
    const CandidateCamera& candidate = solution.candidates[static_cast<size_t>(i)];
    const FrameBuffers picture =
        solver.views().render(candidate.camera, frame.tick, hidden, request);
    cairo_surface_t* image = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    cairo_surface_flush(image);
    unsigned char* data = cairo_image_surface_get_data(image);
    const int stride = cairo_image_surface_get_stride(image);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const uint8_t* rgba = &picture.color[(static_cast<size_t>(y) * w + x) * 4];
        uint32_t* pixel = reinterpret_cast<uint32_t*>(data + y * stride) + x;
        *pixel = (uint32_t{rgba[0]} << 16) | (uint32_t{rgba[1]} << 8) | rgba[2];
      }
    }
    cairo_surface_mark_dirty(image);
    const double x = pad + (i % columns) * (w + pad),
                 y = header + (i / columns) * (h + label + pad);
    cairo_set_source_surface(cr, image, x, y);
    cairo_paint(cr);
    cairo_surface_destroy(image);
    if (!candidate.usable || candidate.offSide) {
      cairo_rectangle(cr, x, y, w, h);
      cairo_set_source_rgba(cr, 1, 1, 1, 0.6);
      cairo_fill(cr);
    }
    if (i == solution.chosen) {
      cairo_rectangle(cr, x - 2, y - 2, w + 4, h + 4);
      cairo_set_source_rgb(cr, 0.9, 0.05, 0.05);
      cairo_set_line_width(cr, 3);
      cairo_stroke(cr);
    }
    char text[96];
    if (!candidate.usable)
      std::snprintf(text, sizeof text, "%d: blocked", i);
    else
      std::snprintf(text, sizeof text, "%d: %.0f%s%s  %d px", i, candidate.score,
                    candidate.offSide ? " 180" : "",
                    candidate.blind      ? " blind"
                    : candidate.advanced ? " adv"
                                         : "",
                    candidate.mainPixels);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, x, y + h + 11);
    cairo_show_text(cr, text);
  }
  cairo_destroy(cr);
  std::string bytes;
  finishSurface(surface, true, bytes, path);
}

}  // namespace gamecomic::director
