#include "log/session.h"

namespace gamecomic {

int Session::findEntity(std::string_view id) const {
  for (size_t i = 0; i < entities.size(); ++i) {
    if (entities[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

int Session::findZone(std::string_view id) const {
  for (size_t i = 0; i < zones.size(); ++i) {
    if (zones[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace gamecomic
