#include "log/session.h"

namespace gamecomic {

void Change::applyTo(EntityState& state) const {
  if (has(Attribute::kPresent)) state.present = values.present;
  if (has(Attribute::kX)) state.x = values.x;
  if (has(Attribute::kY)) state.y = values.y;
  if (has(Attribute::kZ)) state.z = values.z;
  if (has(Attribute::kAngle)) state.angle = values.angle;
  if (has(Attribute::kHealth)) state.health = values.health;
  if (has(Attribute::kArmor)) state.armor = values.armor;
  if (has(Attribute::kWeapon)) state.weapon = values.weapon;
  if (has(Attribute::kZone)) state.zone = values.zone;
  if (has(Attribute::kShielded)) state.shielded = values.shielded;
}

int Session::findEntity(std::string_view id) const {
  for (size_t i = 0; i < entities.size(); ++i) {
    if (entities[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::string> Session::playerIds() const {
  std::vector<std::string> ids;
  for (const Entity& entity : entities) {
    if (entity.entityClass == "player") ids.push_back(entity.id);
  }
  return ids;
}

int Session::findZone(std::string_view id) const {
  for (size_t i = 0; i < zones.size(); ++i) {
    if (zones[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace gamecomic
