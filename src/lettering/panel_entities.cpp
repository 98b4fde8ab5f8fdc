// Entities of a panel from the id buffer.
#include "lettering/panel_entities.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace gamecomic::lettering {

namespace {

struct PixelBounds {
  int minX = INT32_MAX, minY = INT32_MAX, maxX = -1, maxY = -1;
  long long count = 0;
  void add(int x, int y) {
    minX = std::min(minX, x);
    minY = std::min(minY, y);
    maxX = std::max(maxX, x);
    maxY = std::max(maxY, y);
    ++count;
  }
  Rect rect() const {
    return Rect{static_cast<double>(minX), static_cast<double>(minY),
                static_cast<double>(maxX - minX + 1), static_cast<double>(maxY - minY + 1)};
  }
};

// The head is the top of the figure: the centre of its pixels in its top eighth.
Point headPoint(const FrameBuffers& buffers, uint32_t id, const PixelBounds& pixels) {
  const Rect box = pixels.rect();
  const int rows = std::max(1, static_cast<int>(box.height / 8));
  long long sumX = 0, count = 0;
  for (int y = pixels.minY; y < std::min(pixels.maxY + 1, pixels.minY + rows); ++y) {
    const uint32_t* ids = &buffers.ids[static_cast<size_t>(y) * buffers.width];
    for (int x = pixels.minX; x <= pixels.maxX; ++x) {
      if (ids[x] == id) {
        sumX += x;
        ++count;
      }
    }
  }
  const double centreX =
      count > 0 ? static_cast<double>(sumX) / count + 0.5 : box.x + box.width / 2;
  return Point{centreX, box.y + std::max(1.0, box.height * 0.06)};
}

}  // namespace

PanelForeground findPanelForeground(const FrameBuffers& buffers,
                                    const std::vector<std::string>& entityIds, int minPixels) {
  if (buffers.width <= 0 || buffers.height <= 0 || buffers.ids.size() != buffers.pixelCount()) {
    throw std::invalid_argument("findPanelForeground: id buffer does not match the frame size");
  }
  PanelForeground result;
  result.mask = cv::Mat::zeros(buffers.height, buffers.width, CV_8U);
  std::map<uint32_t, PixelBounds> bounds;
  PixelBounds all;
  for (int y = 0; y < buffers.height; ++y) {
    uint8_t* maskRow = result.mask.ptr<uint8_t>(y);
    for (int x = 0; x < buffers.width; ++x) {
      const uint32_t id = buffers.ids[static_cast<size_t>(y) * buffers.width + x];
      if (id == 0) continue;
      if (id > entityIds.size()) {
        throw std::invalid_argument("findPanelForeground: entity id " + std::to_string(id) +
                                    " beyond the " + std::to_string(entityIds.size()) +
                                    " entities of the session");
      }
      maskRow[x] = 255;
      bounds[id].add(x, y);
      all.add(x, y);
    }
  }
  if (all.count > 0) result.box = all.rect();
  for (const auto& [id, pixels] : bounds) {
    if (pixels.count < minPixels) continue;
    PanelEntity entity;
    entity.id = entityIds[id - 1];
    entity.box = pixels.rect();
    entity.head = headPoint(buffers, id, pixels);
    result.entities.push_back(entity);
  }
  return result;
}

}  // namespace gamecomic::lettering
