// Shelf packing and Scale2x (see atlas.h).
#include "render/atlas.h"

namespace gamecomic::render {

std::optional<ShelfPacker::Place> ShelfPacker::place(int w, int h) {
  if (w > width_ || h > maxHeight_) return std::nullopt;
  if (shelfX_ + w > width_) {
    shelfY_ += shelfHeight_;
    shelfX_ = 0;
    shelfHeight_ = 0;
  }
  if (shelfY_ + h > maxHeight_) return std::nullopt;
  const Place result{shelfX_, shelfY_};
  shelfX_ += w;
  if (h > shelfHeight_) shelfHeight_ = h;
  return result;
}

std::vector<uint8_t> scale2x(const std::vector<uint8_t>& texels, int width, int height) {
  auto at = [&](int x, int y) {
    x = x < 0 ? 0 : (x >= width ? width - 1 : x);
    y = y < 0 ? 0 : (y >= height ? height - 1 : y);
    const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(width) + x) * 2;
    // Every uncovered texel is the same nothing, whatever its index.
    return texels[i + 1] == 0 ? uint16_t{0} : static_cast<uint16_t>(texels[i] | texels[i + 1] << 8);
  };
  const int outWidth = width * 2;
  std::vector<uint8_t> out(static_cast<size_t>(outWidth) * static_cast<size_t>(height) * 2 * 2);
  auto put = [&](int x, int y, uint16_t value) {
    const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(outWidth) + x) * 2;
    out[i] = static_cast<uint8_t>(value & 0xff);
    out[i + 1] = static_cast<uint8_t>(value >> 8);
  };
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const uint16_t b = at(x, y - 1), d = at(x - 1, y), e = at(x, y), f = at(x + 1, y),
                     h = at(x, y + 1);
      put(2 * x, 2 * y, d == b && b != f && d != h ? d : e);
      put(2 * x + 1, 2 * y, b == f && b != d && f != h ? f : e);
      put(2 * x, 2 * y + 1, d == h && d != b && h != f ? d : e);
      put(2 * x + 1, 2 * y + 1, h == f && d != h && b != f ? f : e);
    }
  }
  return out;
}

}  // namespace gamecomic::render
