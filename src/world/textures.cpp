// Decoding Doom pictures: patches (column posts), composite wall textures, flats, sprites.
#include "world/textures.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

namespace gamecomic::world {

namespace {

Texture blankTexture(std::string name, TextureKind kind, int width, int height) {
  Texture t;
  t.name = std::move(name);
  t.kind = kind;
  t.width = width;
  t.height = height;
  const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
  t.indices.assign(n, 0);
  t.opaque.assign(n, 0);
  return t;
}

// Draws a patch lump (Doom picture format) into target with its top-left at (originX,
// originY); texels outside the target are clipped. Every read is checked against the lump.
void drawPatch(const LumpReader& patch, Texture& target, int originX, int originY) {
  const int width = patch.u16(0);
  const int height = patch.u16(2);
  if (width == 0 || width > 4096 || height > 4096)
    throw patch.error("not a picture: size " + std::to_string(width) + "x" +
                      std::to_string(height));
  patch.require(8, static_cast<size_t>(width) * 4, "the column offsets");
  for (int column = 0; column < width; ++column) {
    const int x = originX + column;
    size_t at = patch.u32(8 + static_cast<size_t>(column) * 4);
    int top = -1;
    for (int posts = 0;; ++posts) {
      if (posts > 1024) throw patch.error("column " + std::to_string(column) + " does not end");
      const int delta = patch.u8(at);
      if (delta == 0xFF) break;
      // Tall patches: a delta not below the previous top is relative to it.
      top = delta <= top ? top + delta : delta;
      const int length = patch.u8(at + 1);
      patch.require(at + 3, static_cast<size_t>(length) + 1, "a column post");
      if (x >= 0 && x < target.width) {
        for (int i = 0; i < length; ++i) {
          const int y = originY + top + i;
          if (y < 0 || y >= target.height) continue;
          const size_t texel = static_cast<size_t>(y) * target.width + x;
          target.indices[texel] = patch.u8(at + 3 + i);
          target.opaque[texel] = 1;
        }
      }
      at += static_cast<size_t>(length) + 4;
    }
  }
}

Texture decodePatch(const Wad& wad, size_t lump, TextureKind kind) {
  const std::string& name = wad.lump(lump).name;
  LumpReader patch(wad, name, wad.bytes(lump));
  Texture t = blankTexture(name, kind, patch.u16(0), patch.u16(2));
  t.leftOffset = patch.s16(4);
  t.topOffset = patch.s16(6);
  drawPatch(patch, t, 0, 0);
  return t;
}

struct TextureDefinition {
  std::string lump;  // TEXTURE1 or TEXTURE2
  size_t offset = 0;
};

class TextureLoader {
 public:
  TextureLoader(const Wad& wad, TextureSet& set) : wad_(wad), set_(set) {
    if (const auto pnames = wad.find("PNAMES")) {
      LumpReader r(wad, "PNAMES", wad.bytes(*pnames));
      const uint32_t count = r.u32(0);
      r.require(4, static_cast<size_t>(count) * 8, "the patch names");
      for (uint32_t i = 0; i < count; ++i) patchNames_.push_back(r.name8(4 + i * 8));
    }
    for (const char* lump : {"TEXTURE1", "TEXTURE2"}) {
      const auto index = wad.find(lump);
      if (!index) continue;
      LumpReader r(wad, lump, wad.bytes(*index));
      const uint32_t count = r.u32(0);
      r.require(4, static_cast<size_t>(count) * 4, "the texture offsets");
      for (uint32_t i = 0; i < count; ++i) {
        const uint32_t offset = r.u32(4 + i * 4);
        const std::string name = r.name8(offset);
        if (!definitions_.count(name)) definitions_[name] = {lump, offset};
      }
    }
  }

  bool has(const std::string& name) const { return definitions_.count(name) != 0; }

  int load(const std::string& name, TextureKind kind) {
    const auto& definition = definitions_.at(name);
    LumpReader r(wad_, definition.lump, wad_.bytes(*wad_.find(definition.lump)));
    const size_t at = definition.offset;
    const int width = r.u16(at + 12);
    const int height = r.u16(at + 14);
    const int patchCount = r.u16(at + 20);
    if (width == 0 || height == 0 || width > 4096 || height > 4096)
      throw r.error("texture " + name + " has size " + std::to_string(width) + "x" +
                    std::to_string(height));
    Texture t = blankTexture(name, kind, width, height);
    for (int p = 0; p < patchCount; ++p) {
      const size_t patchAt = at + 22 + static_cast<size_t>(p) * 10;
      const int originX = r.s16(patchAt);
      const int originY = r.s16(patchAt + 2);
      const int patchIndex = r.u16(patchAt + 4);
      if (static_cast<size_t>(patchIndex) >= patchNames_.size())
        throw r.error("texture " + name + " uses patch " + std::to_string(patchIndex) +
                      " but PNAMES has " + std::to_string(patchNames_.size()));
      const std::string& patchName = patchNames_[patchIndex];
      const auto lump = wad_.find(patchName);
      if (!lump)
        throw wad_.error("PNAMES",
                         "texture " + name + " uses patch " + patchName + ", which the WAD lacks");
      drawPatch(LumpReader(wad_, patchName, wad_.bytes(*lump)), t, originX, originY);
    }
    set_.textures.push_back(std::move(t));
    return static_cast<int>(set_.textures.size()) - 1;
  }

 private:
  const Wad& wad_;
  TextureSet& set_;
  std::vector<std::string> patchNames_;
  std::map<std::string, TextureDefinition> definitions_;
};

std::string skyTextureName(const std::string& mapName) {
  if (mapName.size() == 4 && mapName[0] == 'E' && mapName[2] == 'M' && mapName[1] >= '1' &&
      mapName[1] <= '4')
    return std::string("SKY") + mapName[1];
  if (mapName.rfind("MAP", 0) == 0) {
    const int number = std::atoi(mapName.c_str() + 3);
    return number < 12 ? "SKY1" : number < 21 ? "SKY2" : "SKY3";
  }
  return "SKY1";
}

void addSpriteLump(TextureSet& set, const std::string& prefix, char frameLetter, char rotation,
                   bool mirrored, int texture) {
  const int frame = frameLetter - 'A';
  if (frame < 0 || frame > 28 || rotation < '0' || rotation > '8') return;
  Sprite& sprite = set.sprites[prefix];
  sprite.prefix = prefix;
  if (static_cast<int>(sprite.frames.size()) <= frame) sprite.frames.resize(frame + 1);
  SpriteFrame& f = sprite.frames[frame];
  if (rotation == '0') {
    f.rotates = false;
    f.texture.fill(texture);
    f.mirrored.fill(mirrored);
  } else {
    f.rotates = true;
    f.texture[rotation - '1'] = texture;
    f.mirrored[rotation - '1'] = mirrored;
  }
}

}  // namespace

int TextureSet::wall(std::string_view name) const {
  const auto found = wallIds.find(name);
  return found == wallIds.end() ? kNoTexture : found->second;
}

int TextureSet::flat(std::string_view name) const {
  const auto found = flatIds.find(name);
  return found == flatIds.end() ? kNoTexture : found->second;
}

const Sprite* TextureSet::sprite(std::string_view prefix) const {
  const auto found = sprites.find(prefix);
  return found == sprites.end() ? nullptr : &found->second;
}

TextureSet loadTextures(const Wad& wad, const Map& map) {
  TextureSet set;
  {
    LumpReader playpal(wad, "PLAYPAL", wad.bytes("PLAYPAL"));
    playpal.require(0, 768, "palette 0");
    for (int i = 0; i < 256; ++i)
      for (int c = 0; c < 3; ++c) set.palette[i][c] = playpal.u8(static_cast<size_t>(i) * 3 + c);
  }
  {
    LumpReader colormap(wad, "COLORMAP", wad.bytes("COLORMAP"));
    colormap.require(0, 32 * 256, "the 32 light maps");
    const size_t present = std::min<size_t>(colormap.size() / 256, 34);
    set.colormaps.resize(34);
    for (size_t m = 0; m < present; ++m)
      for (int i = 0; i < 256; ++i) set.colormaps[m][i] = colormap.u8(m * 256 + i);
    // A COLORMAP with only the light maps: the invulnerability map falls back to full light and
    // the last map to the darkest one.
    if (present < 33) set.colormaps[32] = set.colormaps[0];
    if (present < 34) set.colormaps[33] = set.colormaps[31];
  }

  // Wall textures the sidedefs name, and the sky.
  TextureLoader walls(wad, set);
  for (size_t i = 0; i < map.sidedefs.size(); ++i) {
    const Sidedef& side = map.sidedefs[i];
    for (const std::string* name : {&side.upper, &side.middle, &side.lower}) {
      if (*name == "-" || name->empty() || set.wallIds.count(*name)) continue;
      if (!walls.has(*name))
        throw wad.error("SIDEDEFS of " + map.name, "sidedef " + std::to_string(i) +
                                                       " names texture " + *name +
                                                       ", which TEXTURE1/TEXTURE2 lack");
      set.wallIds[*name] = walls.load(*name, TextureKind::kWall);
    }
  }
  const std::string sky = skyTextureName(map.name);
  if (walls.has(sky)) set.skyTexture = walls.load(sky, TextureKind::kSky);

  // Flats the sectors name (the last lump of a name between the flat markers wins).
  std::map<std::string, size_t> flatLumps;
  for (const auto& [start, end] : {std::pair{"F_START", "F_END"}, std::pair{"FF_START", "FF_END"}})
    for (size_t lump : wad.lumpsBetween(start, end))
      if (wad.lump(lump).size > 0) flatLumps[wad.lump(lump).name] = lump;
  for (size_t i = 0; i < map.sectors.size(); ++i) {
    for (const std::string* name : {&map.sectors[i].floorFlat, &map.sectors[i].ceilingFlat}) {
      if (set.flatIds.count(*name)) continue;
      const auto found = flatLumps.find(*name);
      if (found == flatLumps.end())
        throw wad.error("SECTORS of " + map.name,
                        "sector " + std::to_string(i) + " names flat " + *name +
                            ", which the WAD lacks between F_START and F_END");
      LumpReader r(wad, *name, wad.bytes(found->second));
      r.require(0, 4096, "a 64x64 flat");
      Texture t = blankTexture(*name, TextureKind::kFlat, 64, 64);
      for (size_t k = 0; k < 4096; ++k) t.indices[k] = r.u8(k);
      t.opaque.assign(4096, 1);
      set.textures.push_back(std::move(t));
      set.flatIds[*name] = static_cast<int>(set.textures.size()) - 1;
    }
  }

  // Every sprite.
  std::map<std::string, size_t> spriteLumps;
  for (const auto& [start, end] : {std::pair{"S_START", "S_END"}, std::pair{"SS_START", "SS_END"}})
    for (size_t lump : wad.lumpsBetween(start, end))
      if (wad.lump(lump).size > 0 && wad.lump(lump).name.size() >= 6)
        spriteLumps[wad.lump(lump).name] = lump;
  for (const auto& [name, lump] : spriteLumps) {
    const std::string prefix = name.substr(0, 4);
    set.textures.push_back(decodePatch(wad, lump, TextureKind::kSprite));
    const int id = static_cast<int>(set.textures.size()) - 1;
    addSpriteLump(set, prefix, name[4], name[5], false, id);
    if (name.size() >= 8) addSpriteLump(set, prefix, name[6], name[7], true, id);
  }

  for (Texture& t : set.textures) {
    t.rgba.resize(t.indices.size() * 4);
    for (size_t k = 0; k < t.indices.size(); ++k) {
      const auto& rgb = set.palette[t.indices[k]];
      t.rgba[k * 4] = rgb[0];
      t.rgba[k * 4 + 1] = rgb[1];
      t.rgba[k * 4 + 2] = rgb[2];
      t.rgba[k * 4 + 3] = t.opaque[k] ? 255 : 0;
      if (!t.opaque[k]) t.hasTransparency = true;
    }
  }
  return set;
}

}  // namespace gamecomic::world
