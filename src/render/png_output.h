// PNG files of a frame's buffers, each written atomically: the colour picture, and pictures of
// depth, ids and materials to look at or to hand to other tools.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>

#include "artifacts/frame_buffers.h"

namespace gamecomic::render {

// Steps of the 16-bit depth PNG per map unit: 16383.75 map units at most, 0 where nothing.
inline constexpr double kDepthPngStepsPerUnit = 4.0;

// RGB, 8 bits. REQUIRES: frame.color is filled.
void writeColorPng(const std::filesystem::path& path, const FrameBuffers& frame);
// 16-bit grey: depth * kDepthPngStepsPerUnit, rounded, clamped to 65535.
void writeDepthPng(const std::filesystem::path& path, const FrameBuffers& frame);
// RGB: black for the world, a distinct colour for each entity (the same id always gets the
// same colour).
void writeIdPng(const std::filesystem::path& path, const FrameBuffers& frame);
// RGB: one colour per material, named in the file's Description text.
void writeMaterialPng(const std::filesystem::path& path, const FrameBuffers& frame);

// The false colour of an entity id in writeIdPng (black for 0).
void idColor(uint32_t id, uint8_t rgb[3]);

// Reads an 8-bit RGB or RGBA PNG as RGBA (tests and golden images). Throws InputError.
struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;
};
RgbaImage readPng(const std::filesystem::path& path);
// Writes RGBA, 8 bits.
void writeRgbaPng(const std::filesystem::path& path, const RgbaImage& image);

}  // namespace gamecomic::render
