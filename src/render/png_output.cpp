// PNG writing and reading with libpng, through AtomicFile so no half-written file is left.
#include "render/png_output.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"

namespace gamecomic::render {

namespace {

void writeToStream(png_structp png, png_bytep data, png_size_t length) {
  auto* stream = static_cast<std::ostream*>(png_get_io_ptr(png));
  stream->write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(length));
}
void flushStream(png_structp png) { static_cast<std::ostream*>(png_get_io_ptr(png))->flush(); }

// Writes rows of `bitDepth` bits per channel (16-bit samples big-endian, as PNG stores them).
void writePng(const std::filesystem::path& path, int width, int height, int colorType, int bitDepth,
              const std::vector<uint8_t>& rows, const char* description) {
  AtomicFile file(path);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) throw std::runtime_error("cannot start writing " + path.string());
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("cannot write " + path.string());
  }
  png_set_write_fn(png, &file.stream(), writeToStream, flushStream);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height),
               bitDepth, colorType, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 3);
  png_text text{};
  std::string key = "Description", value = description ? description : "";
  if (description) {
    text.compression = PNG_TEXT_COMPRESSION_NONE;
    text.key = key.data();
    text.text = value.data();
    png_set_text(png, info, &text, 1);
  }
  png_write_info(png, info);
  const int channels =
      colorType == PNG_COLOR_TYPE_GRAY ? 1 : (colorType == PNG_COLOR_TYPE_RGB ? 3 : 4);
  const size_t stride = static_cast<size_t>(width) * channels * (bitDepth / 8);
  for (int y = 0; y < height; ++y) {
    png_write_row(png, const_cast<png_bytep>(rows.data() + stride * static_cast<size_t>(y)));
  }
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  file.commit();
}

void requireSize(const FrameBuffers& frame, size_t have, size_t perPixel, const char* what) {
  if (frame.width <= 0 || frame.height <= 0 || have != frame.pixelCount() * perPixel) {
    throw std::invalid_argument(std::string("PNG output: the frame has no ") + what + " buffer");
  }
}

}  // namespace

void idColor(uint32_t id, uint8_t rgb[3]) {
  if (id == 0) {
    rgb[0] = rgb[1] = rgb[2] = 0;
    return;
  }
  // Hues a golden angle apart, so neighbouring ids differ; full saturation, bright.
  const double hue = std::fmod(static_cast<double>(id) * 0.618033988749895, 1.0) * 6.0;
  const double value = 0.65 + 0.35 * static_cast<double>((id * 7u) % 3u) / 2.0;
  const int sector = static_cast<int>(hue);
  const double f = hue - sector;
  const double p = 0.15 * value, q = value * (1 - 0.85 * f), t = value * (0.15 + 0.85 * f);
  double r = 0, g = 0, b = 0;
  switch (sector % 6) {
    case 0:
      r = value, g = t, b = p;
      break;
    case 1:
      r = q, g = value, b = p;
      break;
    case 2:
      r = p, g = value, b = t;
      break;
    case 3:
      r = p, g = q, b = value;
      break;
    case 4:
      r = t, g = p, b = value;
      break;
    default:
      r = value, g = p, b = q;
      break;
  }
  rgb[0] = static_cast<uint8_t>(std::lround(r * 255));
  rgb[1] = static_cast<uint8_t>(std::lround(g * 255));
  rgb[2] = static_cast<uint8_t>(std::lround(b * 255));
}

void writeColorPng(const std::filesystem::path& path, const FrameBuffers& frame) {
  requireSize(frame, frame.color.size(), 4, "colour");
  std::vector<uint8_t> rows(frame.pixelCount() * 3);
  for (size_t i = 0; i < frame.pixelCount(); ++i) {
    rows[3 * i] = frame.color[4 * i];
    rows[3 * i + 1] = frame.color[4 * i + 1];
    rows[3 * i + 2] = frame.color[4 * i + 2];
  }
  writePng(path, frame.width, frame.height, PNG_COLOR_TYPE_RGB, 8, rows, nullptr);
}

void writeDepthPng(const std::filesystem::path& path, const FrameBuffers& frame) {
  requireSize(frame, frame.depth.size(), 1, "depth");
  std::vector<uint8_t> rows(frame.pixelCount() * 2);
  for (size_t i = 0; i < frame.pixelCount(); ++i) {
    const double steps = std::round(static_cast<double>(frame.depth[i]) * kDepthPngStepsPerUnit);
    const auto value = static_cast<uint16_t>(std::clamp(steps, 0.0, 65535.0));
    rows[2 * i] = static_cast<uint8_t>(value >> 8);
    rows[2 * i + 1] = static_cast<uint8_t>(value & 0xff);
  }
  writePng(path, frame.width, frame.height, PNG_COLOR_TYPE_GRAY, 16, rows,
           "depth along the view axis: 4 steps a map unit, 0 where nothing was drawn");
}

void writeIdPng(const std::filesystem::path& path, const FrameBuffers& frame) {
  requireSize(frame, frame.ids.size(), 1, "id");
  std::vector<uint8_t> rows(frame.pixelCount() * 3);
  for (size_t i = 0; i < frame.pixelCount(); ++i) idColor(frame.ids[i], &rows[3 * i]);
  writePng(path, frame.width, frame.height, PNG_COLOR_TYPE_RGB, 8, rows,
           "entity ids: black for the world, one colour for each entity");
}

void writeMaterialPng(const std::filesystem::path& path, const FrameBuffers& frame) {
  requireSize(frame, frame.material.size(), 1, "material");
  static constexpr uint8_t kColors[6][3] = {
      {0, 0, 0},        // none
      {150, 150, 150},  // wall
      {140, 90, 50},    // floor
      {70, 90, 140},    // ceiling
      {120, 200, 255},  // sky
      {230, 40, 40},    // sprite
  };
  std::vector<uint8_t> rows(frame.pixelCount() * 3);
  for (size_t i = 0; i < frame.pixelCount(); ++i) {
    const uint8_t* color = kColors[frame.material[i] < 6 ? frame.material[i] : 0];
    rows[3 * i] = color[0];
    rows[3 * i + 1] = color[1];
    rows[3 * i + 2] = color[2];
  }
  writePng(
      path, frame.width, frame.height, PNG_COLOR_TYPE_RGB, 8, rows,
      "materials: black none, grey wall, brown floor, blue ceiling, light blue sky, red sprite");
}

void writeRgbaPng(const std::filesystem::path& path, const RgbaImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() !=
          static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 4) {
    throw std::invalid_argument("PNG output: malformed image");
  }
  writePng(path, image.width, image.height, PNG_COLOR_TYPE_RGB_ALPHA, 8, image.rgba, nullptr);
}

RgbaImage readPng(const std::filesystem::path& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    throw InputError({path.string(), 0}, std::string("cannot read the PNG: ") + image.message);
  }
  image.format = PNG_FORMAT_RGBA;
  RgbaImage result;
  result.width = static_cast<int>(image.width);
  result.height = static_cast<int>(image.height);
  result.rgba.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, result.rgba.data(), 0, nullptr)) {
    png_image_free(&image);
    throw InputError({path.string(), 0}, std::string("cannot decode the PNG: ") + image.message);
  }
  return result;
}

}  // namespace gamecomic::render
