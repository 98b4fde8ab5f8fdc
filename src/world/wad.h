// Reading Doom WAD files (IWAD and PWAD): the directory and the bytes of each lump.
//
// A Wad holds the whole file in memory and checks its directory when it is opened: a short
// header, a directory past the end of the file, or a lump whose bytes lie past the end is an
// InputError naming the WAD file and the lump. Nothing is read outside the file's bytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace gamecomic::world {

// Where Debian's freedoom package puts its WADs.
inline constexpr const char* kFreedoom1Path = "/usr/share/games/doom/freedoom1.wad";
inline constexpr const char* kFreedoom2Path = "/usr/share/games/doom/freedoom2.wad";

struct LumpInfo {
  std::string name;  // up to 8 characters, upper case, NUL padding removed
  uint32_t offset = 0;
  uint32_t size = 0;
};

class Wad {
 public:
  // Reads and checks a WAD file. A missing file is an InputError that names the path (and,
  // for the default Freedoom paths, the Debian package freedoom).
  static Wad open(const std::filesystem::path& path);
  // The same from bytes in memory; label names the file in error messages.
  static Wad fromBytes(std::string label, std::vector<uint8_t> bytes);

  const std::string& label() const { return label_; }          // the file name used in messages
  std::span<const uint8_t> contents() const { return data_; }  // the whole file
  size_t lumpCount() const { return lumps_.size(); }
  // REQUIRES: index < lumpCount().
  const LumpInfo& lump(size_t index) const { return lumps_[index]; }
  // The last lump of that name (later lumps override earlier ones), or nullopt.
  std::optional<size_t> find(std::string_view name) const;
  // The first lump of that name at index >= first, or nullopt.
  std::optional<size_t> findFrom(size_t first, std::string_view name) const;
  // The bytes of a lump; always inside the file (checked when opened).
  std::span<const uint8_t> bytes(size_t index) const;
  // The bytes of the lump of that name; an InputError if there is none.
  std::span<const uint8_t> bytes(std::string_view name) const;
  // Indexes of the lumps strictly between the markers start and end (for instance
  // F_START/F_END, S_START/S_END; FF_START/SS_START variants are accepted by the caller
  // passing them). Empty when the markers are absent; an InputError when start has no end.
  std::vector<size_t> lumpsBetween(std::string_view start, std::string_view end) const;

  // An InputError "<wad>: lump NAME[ of MAP]: message".
  InputError error(std::string_view lumpName, const std::string& message) const;

 private:
  std::string label_;
  std::vector<uint8_t> data_;
  std::vector<LumpInfo> lumps_;
};

// Little-endian readers over a lump with bounds checks; they throw the Wad's InputError
// naming the lump when a read would go past its end.
class LumpReader {
 public:
  LumpReader(const Wad& wad, std::string lumpName, std::span<const uint8_t> bytes)
      : wad_(wad), name_(std::move(lumpName)), bytes_(bytes) {}
  size_t size() const { return bytes_.size(); }
  uint8_t u8(size_t at) const;
  int16_t s16(size_t at) const;
  uint16_t u16(size_t at) const;
  uint32_t u32(size_t at) const;
  // An 8-byte name at `at`, upper-cased, NUL padding removed.
  std::string name8(size_t at) const;
  // Throws unless [at, at + count) lies inside the lump.
  void require(size_t at, size_t count, std::string_view what) const;
  InputError error(const std::string& message) const { return wad_.error(name_, message); }

 private:
  const Wad& wad_;
  std::string name_;
  std::span<const uint8_t> bytes_;
};

}  // namespace gamecomic::world
