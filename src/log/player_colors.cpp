#include "log/player_colors.h"

namespace gamecomic {

const std::array<PlayerColorInfo, kPlayerColorCount>& playerColors() {
  // Hues and saturations as Doom's palette has them: its greens lie at 100-117 degrees, its
  // blues at 240, its reds at 0; browns and oranges share a hue and differ in saturation.
  static const std::array<PlayerColorInfo, kPlayerColorCount> colors = {{
      {PlayerColor::kGreen, "green", 115, 25, 0.3, 1, 0},
      {PlayerColor::kIndigo, "indigo", std::nullopt, 0, 0, 0.05, 0},
      {PlayerColor::kBrown, "brown", 30, 25, 0.35, 0.75, 0},
      {PlayerColor::kRed, "red", 0, 20, 0.3, 1, 0},
      {PlayerColor::kBlue, "blue", 240, 20, 0.3, 1, 0},
      {PlayerColor::kGray, "gray", std::nullopt, 0, 0, 0.05, 0},
      {PlayerColor::kYellow, "yellow", 55, 20, 0.3, 1, 0},
      {PlayerColor::kOrange, "orange", 25, 12, 0.85, 1, 0},
      {PlayerColor::kWhite, "white", std::nullopt, 0, 0, 0.05, 0.5},
  }};
  return colors;
}

const PlayerColorInfo& playerColorInfo(PlayerColor color) {
  return playerColors()[static_cast<size_t>(color)];
}

std::optional<PlayerColor> playerColorNamed(std::string_view name) {
  for (const PlayerColorInfo& info : playerColors())
    if (info.name == name) return info.color;
  return std::nullopt;
}

std::vector<std::string> playerColorNames() {
  std::vector<std::string> names;
  for (const PlayerColorInfo& info : playerColors()) names.emplace_back(info.name);
  return names;
}

}  // namespace gamecomic
