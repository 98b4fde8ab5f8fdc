// Level names from a WAD's DEHACKED lump: the [STRINGS] section of its BEX text, read line by
// line over whatever bytes it holds.
#include "world/level_names.h"

#include <array>
#include <cctype>

#include "core/text.h"

namespace gamecomic::world {
namespace {

// A name longer than this is no level's name but something else's text.
constexpr size_t kLongestName = 100;

std::string_view trimmed(std::string_view text) {
  constexpr std::string_view kSpace = " \t\r\f\v";
  const size_t first = text.find_first_not_of(kSpace);
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(kSpace) - first + 1);
}

std::string upper(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

bool digit(char c) { return c >= '0' && c <= '9'; }

// The string that names the map: HUSTR_1..HUSTR_32 for MAP01..MAP32, HUSTR_E1M1 for E1M1.
std::optional<std::string> stringKeyOf(std::string_view mapName) {
  const std::string name = upper(mapName);
  if (name.size() == 5 && name.starts_with("MAP") && digit(name[3]) && digit(name[4])) {
    const int number = (name[3] - '0') * 10 + (name[4] - '0');
    if (number < 1 || number > 32) return std::nullopt;
    return "HUSTR_" + std::to_string(number);
  }
  if (name.size() == 4 && name[0] == 'E' && digit(name[1]) && name[2] == 'M' && digit(name[3]))
    return "HUSTR_" + name;
  return std::nullopt;
}

// Lines that open a DeHackEd block, which ends a [STRINGS] section as a BEX header does.
bool opensBlock(std::string_view line) {
  static constexpr std::array<std::string_view, 12> kBlocks = {
      "THING",  "FRAME", "POINTER", "SOUND", "AMMO",  "WEAPON",
      "SPRITE", "CHEAT", "MISC",    "TEXT",  "PATCH", "INCLUDE"};
  if (line.starts_with('[')) return true;
  if (line.find('=') != std::string_view::npos) return false;
  const std::string word = upper(line.substr(0, line.find_first_of(" \t")));
  for (const std::string_view block : kBlocks)
    if (word == block) return true;
  return false;
}

// The text with BEX's "\n" and every control character as a space, runs of spaces as one,
// bytes that are not UTF-8 dropped, and no C1 control or noncharacter left.
std::string cleaned(std::string_view value) {
  std::string spaced;
  for (size_t i = 0; i < value.size(); ++i) {
    auto c = static_cast<unsigned char>(value[i]);
    if (c == '\\' && i + 1 < value.size() && value[i + 1] == 'n') c = ' ', ++i;
    spaced += static_cast<char>(c < 0x20 || c == 0x7F ? ' ' : c);
  }
  const bool utf8 = textProblem(spaced).empty();
  std::string out;
  for (size_t i = 0; i < spaced.size();) {
    const auto byte = static_cast<unsigned char>(spaced[i]);
    if (byte < 0x80) {
      if (byte != ' ' || (!out.empty() && out.back() != ' ')) out += spaced[i];
      ++i;
      continue;
    }
    if (!utf8) {
      ++i;
      continue;
    }
    // A sequence textProblem found whole and well-formed.
    const size_t length = byte >= 0xF0 ? 4 : byte >= 0xE0 ? 3 : 2;
    unsigned code = byte & (0x7F >> length);
    for (size_t k = 1; k < length; ++k)
      code = (code << 6) | (static_cast<unsigned char>(spaced[i + k]) & 0x3F);
    const bool control =
        code <= 0x9F || (code & 0xFFFE) == 0xFFFE || (code >= 0xFDD0 && code <= 0xFDEF);
    if (!control) out.append(spaced, i, length);
    i += length;
  }
  return std::string(trimmed(out));
}

// The name in a string's value: "C2M5: Fortress 31" is "Fortress 31", "MAP01" none.
std::optional<std::string> nameIn(std::string_view value, std::string_view mapName) {
  std::string text = cleaned(value);
  // The level's id before a colon: short, with a number in it ("MAP01", "C1M1", "level 1").
  const size_t colon = text.find(':');
  if (colon != std::string::npos && colon <= 12) {
    const std::string_view id(text.data(), colon);
    if (id.find_first_of("0123456789") != std::string_view::npos)
      text = std::string(trimmed(std::string_view(text).substr(colon + 1)));
  }
  if (text.empty() || text.size() > kLongestName || upper(text) == upper(mapName))
    return std::nullopt;
  return text;
}

}  // namespace

std::optional<std::string> levelName(const Wad& wad, std::string_view mapName) {
  const auto lump = wad.find("DEHACKED");
  const auto key = stringKeyOf(mapName);
  if (!lump || !key) return std::nullopt;
  const std::span<const uint8_t> bytes = wad.bytes(*lump);
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());

  std::optional<std::string> value;  // the last one given counts, as in the game
  bool inStrings = false;
  bool continued = false;  // the line before ended in a backslash
  bool ours = false;       // and was our key's
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = trimmed(text.substr(start, end - start));
    start = end + 1;
    if (continued) {
      const bool more = line.ends_with('\\');
      if (ours) *value += line.substr(0, line.size() - (more ? 1 : 0));
      continued = more;
      continue;
    }
    if (line.empty() || line.starts_with('#')) continue;
    if (opensBlock(line)) {
      inStrings = upper(line).starts_with("[STRINGS]");
      continue;
    }
    const size_t equals = line.find('=');
    if (!inStrings || equals == std::string_view::npos) continue;
    std::string_view given = trimmed(line.substr(equals + 1));
    continued = given.ends_with('\\');
    if (continued) given.remove_suffix(1);
    ours = upper(trimmed(line.substr(0, equals))) == *key;
    if (ours) value = std::string(given);
  }
  if (!value) return std::nullopt;
  return nameIn(*value, mapName);
}

}  // namespace gamecomic::world
