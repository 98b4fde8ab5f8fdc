// PNG and JPEG encoding with libpng and libjpeg(-turbo), into memory.
#include "publish/image_codec.h"

#include <jpeglib.h>
#include <png.h>

#include <csetjmp>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace gamecomic::publish {
namespace {

void appendPng(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))
      ->append(reinterpret_cast<const char*>(data), length);
}

void flushPng(png_structp) {}

// libjpeg reports errors by calling error_exit, which must not return: it jumps back to the
// encoder (no C++ exception may cross the C library's frames).
struct JpegErrors {
  jpeg_error_mgr manager;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void jpegErrorExit(j_common_ptr info) {
  auto* errors = reinterpret_cast<JpegErrors*>(info->err);
  (*info->err->format_message)(info, errors->message);
  std::longjmp(errors->jump, 1);
}

}  // namespace

std::string encodePng(cairo_surface_t* surface) {
  cairo_surface_flush(surface);
  const int width = cairo_image_surface_get_width(surface);
  const int height = cairo_image_surface_get_height(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  unsigned char* pixels = cairo_image_surface_get_data(surface);
  std::string out;
  std::vector<png_byte> row(static_cast<size_t>(width) * 3);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) throw std::runtime_error("encoding a PNG: out of memory");
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("encoding a PNG failed");
  }
  png_set_write_fn(png, &out, appendPng, flushPng);
  png_set_compression_level(png, 2);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  // Cairo's pixels are native-endian 32-bit xRGB words.
  for (int y = 0; y < height; ++y) {
    const auto* source =
        reinterpret_cast<const uint32_t*>(pixels + static_cast<ptrdiff_t>(y) * stride);
    for (int x = 0; x < width; ++x) {
      const uint32_t p = source[x];
      row[static_cast<size_t>(x) * 3] = static_cast<png_byte>(p >> 16);
      row[static_cast<size_t>(x) * 3 + 1] = static_cast<png_byte>(p >> 8);
      row[static_cast<size_t>(x) * 3 + 2] = static_cast<png_byte>(p);
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

std::string encodeJpeg(cairo_surface_t* surface, int quality, bool gray) {
  cairo_surface_flush(surface);
  const int width = cairo_image_surface_get_width(surface);
  const int height = cairo_image_surface_get_height(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  unsigned char* pixels = cairo_image_surface_get_data(surface);
  std::vector<JSAMPLE> row(static_cast<size_t>(width) * (gray ? 1 : 3));

  jpeg_compress_struct jpeg;
  JpegErrors errors;
  jpeg.err = jpeg_std_error(&errors.manager);
  errors.manager.error_exit = jpegErrorExit;
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  if (setjmp(errors.jump)) {
    jpeg_destroy_compress(&jpeg);
    std::free(buffer);
    throw std::runtime_error(std::string("encoding a JPEG: ") + errors.message);
  }
  jpeg_create_compress(&jpeg);
  jpeg_mem_dest(&jpeg, &buffer, &size);
  jpeg.image_width = static_cast<JDIMENSION>(width);
  jpeg.image_height = static_cast<JDIMENSION>(height);
  jpeg.input_components = gray ? 1 : 3;
  jpeg.in_color_space = gray ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_set_defaults(&jpeg);
  jpeg_set_quality(&jpeg, quality, TRUE);
  jpeg_start_compress(&jpeg, TRUE);
  while (jpeg.next_scanline < jpeg.image_height) {
    const auto* source = reinterpret_cast<const uint32_t*>(
        pixels + static_cast<ptrdiff_t>(jpeg.next_scanline) * stride);
    for (int x = 0; x < width; ++x) {
      const uint32_t p = source[x];
      if (gray) {
        row[static_cast<size_t>(x)] = static_cast<JSAMPLE>(p & 0xff);  // already gray: R = G = B
      } else {
        row[static_cast<size_t>(x) * 3] = static_cast<JSAMPLE>(p >> 16);
        row[static_cast<size_t>(x) * 3 + 1] = static_cast<JSAMPLE>(p >> 8);
        row[static_cast<size_t>(x) * 3 + 2] = static_cast<JSAMPLE>(p);
      }
    }
    JSAMPROW rows[] = {row.data()};
    jpeg_write_scanlines(&jpeg, rows, 1);
  }
  jpeg_finish_compress(&jpeg);
  jpeg_destroy_compress(&jpeg);
  std::string out(reinterpret_cast<const char*>(buffer), size);
  std::free(buffer);
  return out;
}

void attachJpeg(cairo_surface_t* surface, int quality, bool gray) {
  const std::string jpeg = encodeJpeg(surface, quality, gray);
  auto* data = static_cast<unsigned char*>(std::malloc(jpeg.size()));
  if (!data) throw std::bad_alloc();
  std::memcpy(data, jpeg.data(), jpeg.size());
  const cairo_status_t status = cairo_surface_set_mime_data(surface, CAIRO_MIME_TYPE_JPEG, data,
                                                            jpeg.size(), std::free, data);
  if (status != CAIRO_STATUS_SUCCESS) {
    std::free(data);
    throw std::runtime_error(std::string("attaching JPEG data: ") + cairo_status_to_string(status));
  }
}

}  // namespace gamecomic::publish
