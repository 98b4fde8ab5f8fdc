// Shelf packing (see atlas.h).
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

}  // namespace gamecomic::render
