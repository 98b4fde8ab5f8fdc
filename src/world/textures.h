// The pictures of a map: wall textures composed from patches (PNAMES, TEXTURE1/TEXTURE2),
// flats, sprites with their rotations, and the sky, decoded with the WAD's PLAYPAL and kept
// both as palette indexes (for Doom's COLORMAP light) and as RGBA.
//
// Texture ids are indexes into TextureSet::textures. Every wall texture and flat the map
// names is loaded (a name the WAD lacks is an InputError naming the sidedef or sector), and
// every sprite of the WAD. Sprites keep the WAD's colours: a player of another colour is
// drawn through a translation of the palette (world/player_translation.h).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "world/map.h"
#include "world/wad.h"

namespace gamecomic::world {

inline constexpr int kNoTexture = -1;

enum class TextureKind : uint8_t { kWall, kFlat, kSprite, kSky };

struct Texture {
  std::string name;  // lump or texture name
  TextureKind kind = TextureKind::kWall;
  int width = 0;
  int height = 0;
  // Sprites (Doom patch offsets): texel column leftOffset lies on the thing's centre and
  // row 0 lies topOffset units above the thing's z (its feet), one texel a map unit.
  int leftOffset = 0;
  int topOffset = 0;
  bool hasTransparency = false;  // some texel is see-through (masked walls, sprites)
  std::vector<uint8_t> indices;  // palette indexes, row-major, row 0 at the top
  std::vector<uint8_t> opaque;   // 1 where a texel is drawn, 0 where it is transparent
  std::vector<uint8_t> rgba;     // RGBA8 with PLAYPAL 0, alpha 0 where transparent
};

// One animation frame of a sprite, seen from 8 directions. Rotation r (0..7) is Doom's sprite
// rotation r + 1: 0 = the thing faces the viewer, 4 = the viewer sees its back (the renderer picks
// it with render::spriteRotation). A frame without rotations has the same texture in all 8.
struct SpriteFrame {
  bool rotates = false;
  std::array<int, 8> texture = {kNoTexture, kNoTexture, kNoTexture, kNoTexture,
                                kNoTexture, kNoTexture, kNoTexture, kNoTexture};
  std::array<bool, 8> mirrored = {};  // draw the texture flipped left to right
};

struct Sprite {
  std::string prefix;               // "TROO"
  std::vector<SpriteFrame> frames;  // index = frame letter - 'A'; missing frames have no texture
};

struct TextureSet {
  std::vector<Texture> textures;
  std::array<std::array<uint8_t, 3>, 256> palette = {};  // PLAYPAL palette 0
  std::vector<std::array<uint8_t, 256>> colormaps;       // COLORMAP: 34 maps, 0 brightest
  int skyTexture = kNoTexture;                           // the map's sky (SKY1..SKY4)

  // Lookups by name; kNoTexture for "-" or an unknown name.
  int wall(std::string_view name) const;
  int flat(std::string_view name) const;
  // A sprite by prefix; nullptr if absent.
  const Sprite* sprite(std::string_view prefix) const;

  std::map<std::string, int, std::less<>> wallIds;
  std::map<std::string, int, std::less<>> flatIds;
  std::map<std::string, Sprite, std::less<>> sprites;  // "TROO", "PLAY", ...
};

// Loads what the map needs. The sky is SKY1 for episode 1 / MAP01-11, SKY2 for episode 2 /
// MAP12-20, SKY3 for episode 3 / MAP21-32, SKY4 for episode 4.
TextureSet loadTextures(const Wad& wad, const Map& map);

}  // namespace gamecomic::world
