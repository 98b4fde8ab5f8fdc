// What a panel shows of the entities, from the renderer's id buffer: each entity's pixels,
// bounding box and head point, and the box of the whole foreground (Panel::entities and
// Panel::foreground of the panels artifact).
#pragma once

#include <cstddef>  // before frame_buffers.h, which uses size_t
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "artifacts/frame_buffers.h"
#include "artifacts/panel_set.h"

namespace gamecomic::lettering {

struct PanelForeground {
  std::vector<PanelEntity> entities;  // in id order
  Rect box;                           // of every entity; empty when none is in view
  cv::Mat mask;                       // 8-bit, 255 where an entity is
};

// entityIds[i] names the entity whose pixels carry id i + 1 (Session::entities order).
// The head point is the centre of the entity's top rows, a little below its top (no camera
// needed). Entities with fewer than minPixels pixels are too small to speak from and are left out
// of entities (they stay in the mask). An id beyond entityIds throws std::invalid_argument (a
// renderer bug, not bad input).
PanelForeground findPanelForeground(const FrameBuffers& buffers,
                                    const std::vector<std::string>& entityIds, int minPixels = 12);

}  // namespace gamecomic::lettering
