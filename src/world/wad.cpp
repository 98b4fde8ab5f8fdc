// WAD directory reading with every offset checked against the file's size.
#include "world/wad.h"

#include <cctype>
#include <cstring>
#include <fstream>

namespace gamecomic::world {

namespace {

uint32_t readU32(const std::vector<uint8_t>& data, size_t at) {
  return static_cast<uint32_t>(data[at]) | static_cast<uint32_t>(data[at + 1]) << 8 |
         static_cast<uint32_t>(data[at + 2]) << 16 | static_cast<uint32_t>(data[at + 3]) << 24;
}

std::string cleanName(const uint8_t* raw) {
  std::string name;
  for (int i = 0; i < 8 && raw[i] != 0; ++i)
    name += static_cast<char>(std::toupper(static_cast<unsigned char>(raw[i])));
  return name;
}

// A name fit for a message: printable characters only.
std::string printable(std::string_view name) {
  std::string out;
  for (char c : name) out += (c >= 32 && c < 127) ? c : '?';
  return out;
}

}  // namespace

Wad Wad::open(const std::filesystem::path& path) {
  const std::string label = path.filename().string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status))
    throw InputError(FileLoc{path.string(), 0}, "is a folder, not a WAD file");
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    throw InputError(FileLoc{path.string(), 0},
                     "is not a regular file (a device, a pipe or a socket), not a WAD file");
  }
  if (!std::filesystem::is_regular_file(status)) {
    std::string message = "no such WAD file " + path.string();
    if (path == kFreedoom1Path || path == kFreedoom2Path || path.filename() == "freedoom1.wad" ||
        path.filename() == "freedoom2.wad")
      message += " (install the Debian package freedoom, or pass --wad PATH)";
    throw InputError(FileLoc{path.string(), 0}, message);
  }
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError(FileLoc{path.string(), 0}, "cannot read the WAD file");
  const std::streamoff size = in.tellg();
  std::vector<uint8_t> bytes(size > 0 ? static_cast<size_t>(size) : 0);
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size())))
    throw InputError(FileLoc{path.string(), 0}, "cannot read the WAD file");
  return fromBytes(label, std::move(bytes));
}

Wad Wad::fromBytes(std::string label, std::vector<uint8_t> bytes) {
  Wad wad;
  wad.label_ = std::move(label);
  wad.data_ = std::move(bytes);
  const auto& data = wad.data_;
  if (data.size() < 12)
    throw wad.error("header", "the file is " + std::to_string(data.size()) +
                                  " bytes, shorter than a WAD header (12)");
  if (std::memcmp(data.data(), "IWAD", 4) != 0 && std::memcmp(data.data(), "PWAD", 4) != 0)
    throw wad.error("header", "not a WAD file (it does not start with IWAD or PWAD)");
  const uint32_t count = readU32(data, 4);
  const uint32_t directory = readU32(data, 8);
  const uint64_t directoryEnd =
      static_cast<uint64_t>(directory) + static_cast<uint64_t>(count) * 16;
  if (directory > data.size() || directoryEnd > data.size())
    throw wad.error("directory",
                    "the directory of " + std::to_string(count) + " lumps at offset " +
                        std::to_string(directory) + " runs past the end of the file (" +
                        std::to_string(data.size()) + " bytes): the file is truncated");
  wad.lumps_.reserve(count);
  for (uint32_t i = 0; i < count; ++i) {
    const size_t at = directory + static_cast<size_t>(i) * 16;
    LumpInfo info;
    info.offset = readU32(data, at);
    info.size = readU32(data, at + 4);
    info.name = cleanName(&data[at + 8]);
    if (static_cast<uint64_t>(info.offset) + info.size > data.size())
      throw wad.error(info.name, "lump " + std::to_string(i) + " (" + std::to_string(info.size) +
                                     " bytes at offset " + std::to_string(info.offset) +
                                     ") runs past the end of the file (" +
                                     std::to_string(data.size()) + " bytes)");
    wad.lumps_.push_back(std::move(info));
  }
  return wad;
}

std::optional<size_t> Wad::find(std::string_view name) const {
  for (size_t i = lumps_.size(); i-- > 0;)
    if (lumps_[i].name == name) return i;
  return std::nullopt;
}

std::optional<size_t> Wad::findFrom(size_t first, std::string_view name) const {
  for (size_t i = first; i < lumps_.size(); ++i)
    if (lumps_[i].name == name) return i;
  return std::nullopt;
}

std::span<const uint8_t> Wad::bytes(size_t index) const {
  const LumpInfo& info = lumps_.at(index);
  return {data_.data() + info.offset, info.size};
}

std::span<const uint8_t> Wad::bytes(std::string_view name) const {
  const auto index = find(name);
  if (!index) throw error(name, "the WAD has no such lump");
  return bytes(*index);
}

std::vector<size_t> Wad::lumpsBetween(std::string_view start, std::string_view end) const {
  std::vector<size_t> inside;
  for (size_t i = 0; i < lumps_.size(); ++i) {
    if (lumps_[i].name != start) continue;
    const auto stop = findFrom(i + 1, end);
    if (!stop) throw error(start, "the marker has no " + std::string(end) + " after it");
    for (size_t j = i + 1; j < *stop; ++j) inside.push_back(j);
    i = *stop;
  }
  return inside;
}

InputError Wad::error(std::string_view lumpName, const std::string& message) const {
  return InputError(FileLoc{label_, 0}, "lump " + printable(lumpName) + ": " + message);
}

uint8_t LumpReader::u8(size_t at) const {
  require(at, 1, "a byte");
  return bytes_[at];
}

uint16_t LumpReader::u16(size_t at) const {
  require(at, 2, "a 16-bit number");
  return static_cast<uint16_t>(bytes_[at] | bytes_[at + 1] << 8);
}

int16_t LumpReader::s16(size_t at) const { return static_cast<int16_t>(u16(at)); }

uint32_t LumpReader::u32(size_t at) const {
  require(at, 4, "a 32-bit number");
  return static_cast<uint32_t>(bytes_[at]) | static_cast<uint32_t>(bytes_[at + 1]) << 8 |
         static_cast<uint32_t>(bytes_[at + 2]) << 16 | static_cast<uint32_t>(bytes_[at + 3]) << 24;
}

std::string LumpReader::name8(size_t at) const {
  require(at, 8, "a name");
  return cleanName(bytes_.data() + at);
}

void LumpReader::require(size_t at, size_t count, std::string_view what) const {
  if (at > bytes_.size() || count > bytes_.size() - at)
    throw error("reading " + std::string(what) + " at byte " + std::to_string(at) +
                " goes past the end (" + std::to_string(bytes_.size()) + " bytes)");
}

}  // namespace gamecomic::world
