// Doom's player translations: the green ramp of the palette (0x70..0x7f, the colour of the
// player sprite's suit) recoloured into another ramp of the same palette, on palette indices,
// so that a player of any colour is drawn in the palette's own colours and lit by COLORMAP as
// the game lights it.
//
//   const auto table = playerTranslation(palette, PlayerColor::kBlue);
//   index = table[index];  // 0x7a (a mid green) becomes 0xc8, Doom's pure blue
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "log/player_colors.h"

namespace gamecomic::world {

inline constexpr int kGreenRampFirst = 0x70;
inline constexpr int kGreenRampSize = 16;

// The palette index every index becomes for a player of this colour: identity outside the green
// ramp, and for green. Indigo is Doom's own translation, the ramp at 0x60. Any other colour is
// found in the palette (RGB, 256 entries): of the runs of consecutive entries of its hue and
// saturation (the palette's ramps), the one whose lightnesses lie nearest the green ramp's; each
// green entry then takes the entry of that ramp nearest in lightness, with the green ramp's range
// of lightness stretched over the ramp's (and lifted toward white by the colour's lift). A
// palette without such a ramp leaves the player green.
std::array<uint8_t, 256> playerTranslation(std::span<const uint8_t, 768> palette,
                                           PlayerColor color);

}  // namespace gamecomic::world
