// Shelf packing of pictures into one texture: rows of pictures, tallest first.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace gamecomic::render {

class ShelfPacker {
 public:
  // maxHeight: the tallest the atlas may grow.
  ShelfPacker(int width, int maxHeight) : width_(width), maxHeight_(maxHeight) {}

  struct Place {
    int x = 0;
    int y = 0;
  };
  // Where a w x h picture goes, or nullopt when the atlas is full.
  std::optional<Place> place(int w, int h);
  // The height used so far.
  int usedHeight() const { return shelfY_ + shelfHeight_; }
  void clear() { shelfX_ = shelfY_ = shelfHeight_ = 0; }

 private:
  int width_;
  int maxHeight_;
  int shelfX_ = 0;
  int shelfY_ = 0;
  int shelfHeight_ = 0;
};

// Scale2x (EPX) of a picture of width x height texels, two bytes each (palette index and
// coverage), compared whole: each texel becomes four, and a diagonal staircase of texels a
// smooth diagonal, while edges along the axes and every colour stay as they were (no colour is
// invented, so a paletted picture stays paletted). Returns the 2*width x 2*height texels.
std::vector<uint8_t> scale2x(const std::vector<uint8_t>& texels, int width, int height);

}  // namespace gamecomic::render
