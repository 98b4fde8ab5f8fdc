// The colours a player can be drawn in: the words of the log's `color` attribute
// (docs/log-format.md) and what each means, shared by the log's reader, the simulator, the
// renderer (which turns a colour into a translation of Doom's palette) and the report (which
// checks that a player is drawn in its colour).
//
//   const std::optional<PlayerColor> color = playerColorNamed("blue");
//   playerColorInfo(*color).hue;  // 240
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gamecomic {

// Green is the player sprite as drawn; indigo is Doom's own second colour (the game's grey
// ramp); every other colour is drawn from a ramp of the palette of its hue.
enum class PlayerColor : uint8_t {
  kGreen = 0,
  kIndigo,
  kBrown,
  kRed,
  kBlue,
  kGray,
  kYellow,
  kOrange,
  kWhite,
};
inline constexpr int kPlayerColorCount = 9;

// What a colour's name means, in HSV terms (hue in degrees, saturation 0..1).
struct PlayerColorInfo {
  PlayerColor color = PlayerColor::kGreen;
  std::string_view name;
  std::optional<double> hue;  // none for the colours without one (gray, white, indigo)
  double hueTolerance = 0;    // degrees either side of hue a shade of the colour may lie
  double minSaturation = 0;   // the saturation a shade of the colour has
  double maxSaturation = 1;
  double lift = 0;  // 0..1: how far toward white its shades lie (white is a lifted gray)
};

// Every colour, in the enum's order.
const std::array<PlayerColorInfo, kPlayerColorCount>& playerColors();
const PlayerColorInfo& playerColorInfo(PlayerColor color);
// The colour of a name of the log ("blue"); nullopt for any other word, the empty one included.
std::optional<PlayerColor> playerColorNamed(std::string_view name);
// The names, in the enum's order: green, indigo, brown, red, blue, gray, yellow, orange, white.
std::vector<std::string> playerColorNames();

}  // namespace gamecomic
