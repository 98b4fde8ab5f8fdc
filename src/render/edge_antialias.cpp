// Geometry-guided FXAA (see edge_antialias.h).
#include "render/edge_antialias.h"

#include <algorithm>
#include <cmath>

namespace gamecomic::render {

namespace {

struct Rgb {
  float r = 0, g = 0, b = 0;
};
Rgb operator+(Rgb a, Rgb b) { return {a.r + b.r, a.g + b.g, a.b + b.b}; }
Rgb operator*(Rgb a, float k) { return {a.r * k, a.g * k, a.b * k}; }
float luma(Rgb c) { return 0.299f * c.r + 0.587f * c.g + 0.114f * c.b; }

class Picture {
 public:
  Picture(const uint8_t* rgba, int width, int height)
      : rgba_(rgba), width_(width), height_(height) {}

  Rgb texel(int x, int y) const {
    x = std::clamp(x, 0, width_ - 1);
    y = std::clamp(y, 0, height_ - 1);
    const uint8_t* p = rgba_ + (static_cast<size_t>(y) * width_ + x) * 4;
    return {p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f};
  }
  // Bilinear, at a position in pixels (pixel centres at +0.5).
  Rgb sample(float x, float y) const {
    const float fx = x - 0.5f, fy = y - 0.5f;
    const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
    const float tx = fx - x0, ty = fy - y0;
    const Rgb top = texel(x0, y0) * (1 - tx) + texel(x0 + 1, y0) * tx;
    const Rgb bottom = texel(x0, y0 + 1) * (1 - tx) + texel(x0 + 1, y0 + 1) * tx;
    return top * (1 - ty) + bottom * ty;
  }

 private:
  const uint8_t* rgba_;
  int width_;
  int height_;
};

uint8_t toByte(float value) {
  return static_cast<uint8_t>(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

}  // namespace

bool surfacesDiffer(const FrameBuffers& frame, size_t a, size_t b) {
  if (frame.ids[a] != frame.ids[b] || frame.material[a] != frame.material[b]) return true;
  const float da = frame.depth[a], db = frame.depth[b];
  return std::abs(da - db) > 0.03f * std::min(da, db) + 2.0f;
}

void antialiasEdges(FrameBuffers& frame, std::vector<uint8_t>& scratch) {
  const int width = frame.width, height = frame.height;
  const size_t pixels = frame.pixelCount();
  // The colour as drawn, then one flag a pixel: on an edge or not.
  scratch.resize(pixels * 5);
  std::copy(frame.color.begin(), frame.color.end(), scratch.begin());
  uint8_t* onEdge = scratch.data() + pixels * 4;
  std::fill(onEdge, onEdge + pixels, 0);
  const uint32_t* ids = frame.ids.data();
  const uint8_t* material = frame.material.data();
  const float* depth = frame.depth.data();
  auto differ = [&](size_t a, size_t b) {
    return ids[a] != ids[b] || material[a] != material[b] ||
           std::abs(depth[a] - depth[b]) > 0.03f * std::min(depth[a], depth[b]) + 2.0f;
  };
  const auto stride = static_cast<size_t>(width);
  for (int y = 0; y < height; ++y) {
    const size_t row = static_cast<size_t>(y) * stride;
    for (size_t i = row; i + 1 < row + stride; ++i) {
      if (differ(i, i + 1)) onEdge[i] = onEdge[i + 1] = 1;
    }
    if (y + 1 < height) {
      for (size_t i = row; i < row + stride; ++i) {
        if (differ(i, i + stride)) onEdge[i] = onEdge[i + stride] = 1;
      }
    }
  }
  const Picture picture(scratch.data(), width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const size_t i = static_cast<size_t>(y) * width + x;
      if (!onEdge[i]) continue;
      const float cx = x + 0.5f, cy = y + 0.5f;
      const float lumaNW = luma(picture.texel(x - 1, y - 1));
      const float lumaNE = luma(picture.texel(x + 1, y - 1));
      const float lumaSW = luma(picture.texel(x - 1, y + 1));
      const float lumaSE = luma(picture.texel(x + 1, y + 1));
      const float lumaM = luma(picture.texel(x, y));
      const float lumaMin = std::min({lumaM, lumaNW, lumaNE, lumaSW, lumaSE});
      const float lumaMax = std::max({lumaM, lumaNW, lumaNE, lumaSW, lumaSE});
      float dx = -((lumaNW + lumaNE) - (lumaSW + lumaSE));
      float dy = (lumaNW + lumaSW) - (lumaNE + lumaSE);
      const float reduce =
          std::max((lumaNW + lumaNE + lumaSW + lumaSE) * (0.25f / 8.0f), 1.0f / 128.0f);
      const float scale = 1.0f / (std::min(std::abs(dx), std::abs(dy)) + reduce);
      dx = std::clamp(dx * scale, -8.0f, 8.0f);
      dy = std::clamp(dy * scale, -8.0f, 8.0f);
      const Rgb twoTaps =
          (picture.sample(cx + dx * (1.0f / 3.0f - 0.5f), cy + dy * (1.0f / 3.0f - 0.5f)) +
           picture.sample(cx + dx * (2.0f / 3.0f - 0.5f), cy + dy * (2.0f / 3.0f - 0.5f))) *
          0.5f;
      const Rgb fourTaps = twoTaps * 0.5f + (picture.sample(cx - dx * 0.5f, cy - dy * 0.5f) +
                                             picture.sample(cx + dx * 0.5f, cy + dy * 0.5f)) *
                                                0.25f;
      const float lumaFour = luma(fourTaps);
      const Rgb result = (lumaFour < lumaMin || lumaFour > lumaMax) ? twoTaps : fourTaps;
      uint8_t* out = &frame.color[i * 4];
      out[0] = toByte(result.r);
      out[1] = toByte(result.g);
      out[2] = toByte(result.b);
    }
  }
}

}  // namespace gamecomic::render
