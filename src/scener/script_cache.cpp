#include "scener/script_cache.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/hash.h"

namespace gamecomic::scener {
namespace {

constexpr char kMagic[8] = {'G', 'C', 'S', 'C', 'R', 'I', 'P', 'T'};

// Little-endian writing, whatever the machine.
class Encoder {
 public:
  void u8(uint8_t value) { bytes_.push_back(static_cast<char>(value)); }
  void u16(uint16_t value) {
    for (int i = 0; i < 2; ++i) u8(static_cast<uint8_t>(value >> (8 * i)));
  }
  void u32(uint32_t value) {
    for (int i = 0; i < 4; ++i) u8(static_cast<uint8_t>(value >> (8 * i)));
  }
  void i32(int32_t value) { u32(static_cast<uint32_t>(value)); }
  void u64(uint64_t value) {
    for (int i = 0; i < 8; ++i) u8(static_cast<uint8_t>(value >> (8 * i)));
  }
  void text(const std::string& value) {
    u32(static_cast<uint32_t>(value.size()));
    bytes_ += value;
  }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

// Bounds-checked reading: any read past the end makes the decoder fail, and stay failed.
class Decoder {
 public:
  explicit Decoder(std::string_view bytes) : bytes_(bytes) {}
  bool ok() const { return ok_; }
  size_t remaining() const { return ok_ ? bytes_.size() - at_ : 0; }
  uint64_t read(int size) {
    if (!ok_ || bytes_.size() - at_ < static_cast<size_t>(size)) {
      ok_ = false;
      return 0;
    }
    uint64_t value = 0;
    for (int i = 0; i < size; ++i)
      value |= static_cast<uint64_t>(static_cast<unsigned char>(bytes_[at_ + i])) << (8 * i);
    at_ += static_cast<size_t>(size);
    return value;
  }
  uint8_t u8() { return static_cast<uint8_t>(read(1)); }
  uint16_t u16() { return static_cast<uint16_t>(read(2)); }
  uint32_t u32() { return static_cast<uint32_t>(read(4)); }
  int32_t i32() { return static_cast<int32_t>(u32()); }
  uint64_t u64() { return read(8); }
  std::string text() {
    const uint32_t size = u32();
    if (!ok_ || remaining() < size) {
      ok_ = false;
      return {};
    }
    std::string value(bytes_.substr(at_, size));
    at_ += size;
    return value;
  }
  // A count of records of recordSize bytes each that the rest of the input can hold.
  uint32_t count(size_t recordSize) {
    const uint32_t n = u32();
    if (ok_ && static_cast<uint64_t>(n) * recordSize > remaining()) ok_ = false;
    return ok_ ? n : 0;
  }

 private:
  std::string_view bytes_;
  size_t at_ = 0;
  bool ok_ = true;
};

void encodeFirstUses(Encoder& out, const std::vector<FirstUse>& uses) {
  out.u32(static_cast<uint32_t>(uses.size()));
  for (const FirstUse& use : uses) {
    out.text(use.name);
    out.i32(use.line);
  }
}

std::vector<FirstUse> decodeFirstUses(Decoder& in) {
  std::vector<FirstUse> uses(in.count(8));
  for (FirstUse& use : uses) {
    use.name = in.text();
    use.line = in.i32();
  }
  return uses;
}

void encodeOffsets(Encoder& out, const std::vector<uint32_t>& offsets) {
  for (const uint32_t offset : offsets) out.u32(offset);
}

// entityCount + 1 offsets, from 0, never decreasing, ending at the record count.
bool decodeOffsets(Decoder& in, int entityCount, size_t records, std::vector<uint32_t>& offsets) {
  offsets.resize(static_cast<size_t>(entityCount) + 1);
  for (uint32_t& offset : offsets) offset = in.u32();
  if (!in.ok() || offsets.front() != 0 || offsets.back() != records) return false;
  for (size_t i = 1; i < offsets.size(); ++i) {
    if (offsets[i] < offsets[i - 1]) return false;
  }
  return true;
}

}  // namespace

std::filesystem::path defaultCacheDir() {
  // The XDG base directory specification: a relative path is invalid and is ignored.
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg == '/')
    return std::filesystem::path(xdg) / "gamecomic";
  if (const char* home = std::getenv("HOME"); home && *home) {
    return std::filesystem::path(home) / ".cache" / "gamecomic";
  }
  return {};
}

std::filesystem::path scriptCachePath(const std::filesystem::path& dir, uint64_t key) {
  char name[32];
  std::snprintf(name, sizeof name, "script-%016llx.bin", static_cast<unsigned long long>(key));
  return dir / name;
}

std::string encodeScript(const InteractionScript& script) {
  Encoder out;
  out.bytes().append(kMagic, sizeof kMagic);
  out.u32(kInteractionScriptVersion);
  out.u64(script.key);
  out.i32(script.lastTick);
  out.i32(script.entityCount);
  out.u32(static_cast<uint32_t>(script.kinds.size()));
  for (const std::string& kind : script.kinds) out.text(kind);
  encodeFirstUses(out, script.passages);
  encodeFirstUses(out, script.unnamedKinds);
  out.u32(static_cast<uint32_t>(script.interactions.size()));
  encodeOffsets(out, script.interactionStart);
  for (const Interaction& interaction : script.interactions) {
    out.i32(interaction.start);
    out.i32(interaction.end);
    out.i32(interaction.other);
    out.u16(interaction.kind);
    out.u8(interaction.target);
    out.u8(0);
  }
  out.u32(static_cast<uint32_t>(script.moves.size()));
  encodeOffsets(out, script.moveStart);
  for (const LocationChange& move : script.moves) {
    out.i32(move.tick);
    out.i32(move.zone);
    out.i32(move.from);
    out.i32(move.passage);
  }
  out.u64(ContentHash().add(out.bytes()).value());
  return std::move(out.bytes());
}

std::optional<InteractionScript> decodeScript(std::string_view bytes, uint64_t key) {
  if (bytes.size() < sizeof kMagic + 8 || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    return std::nullopt;
  const std::string_view body = bytes.substr(0, bytes.size() - 8);
  Decoder checksum(bytes.substr(bytes.size() - 8));
  if (checksum.u64() != ContentHash().add(body).value()) return std::nullopt;

  Decoder in(body.substr(sizeof kMagic));
  if (in.u32() != kInteractionScriptVersion || in.u64() != key) return std::nullopt;
  InteractionScript script;
  script.key = key;
  script.lastTick = in.i32();
  script.entityCount = in.i32();
  if (!in.ok() || script.lastTick < 0 || script.entityCount < 0 ||
      static_cast<size_t>(script.entityCount) > in.remaining() / 8) {
    return std::nullopt;
  }
  script.kinds.resize(in.count(4));
  for (std::string& kind : script.kinds) kind = in.text();
  script.passages = decodeFirstUses(in);
  script.unnamedKinds = decodeFirstUses(in);
  if (!in.ok() || script.kinds.empty() || script.kinds.size() > 0xffff) return std::nullopt;

  script.interactions.resize(in.count(16));
  if (!decodeOffsets(in, script.entityCount, script.interactions.size(), script.interactionStart))
    return std::nullopt;
  for (Interaction& interaction : script.interactions) {
    interaction.start = in.i32();
    interaction.end = in.i32();
    interaction.other = in.i32();
    interaction.kind = in.u16();
    interaction.target = in.u8();
    interaction.unused = in.u8();
    if (interaction.start < 0 || interaction.end <= interaction.start ||
        interaction.end > script.lastTick + 1 || interaction.other < -1 ||
        interaction.other >= script.entityCount || interaction.kind >= script.kinds.size() ||
        interaction.target > 1 || interaction.unused != 0) {
      return std::nullopt;
    }
  }
  script.moves.resize(in.count(16));
  if (!decodeOffsets(in, script.entityCount, script.moves.size(), script.moveStart))
    return std::nullopt;
  for (LocationChange& move : script.moves) {
    move.tick = in.i32();
    move.zone = in.i32();
    move.from = in.i32();
    move.passage = in.i32();
    if (move.tick < 0 || move.tick > script.lastTick || move.zone < -1 || move.from < -1 ||
        move.passage < -1 || move.passage >= static_cast<int32_t>(script.passages.size())) {
      return std::nullopt;
    }
  }
  if (!in.ok() || in.remaining() != 0) return std::nullopt;
  return script;
}

ScriptResult obtainInteractionScript(const Session& session, uint64_t logHash,
                                     const Profile& profile, const CacheOptions& cache) {
  const uint64_t key = scriptKey(logHash, profile);
  ScriptResult result;
  const bool cached = !cache.dir.empty();
  const std::filesystem::path path =
      cached ? scriptCachePath(cache.dir, key) : std::filesystem::path();
  if (cached) {
    std::ifstream in(path, std::ios::binary);
    if (in) {
      std::ostringstream bytes;
      bytes << in.rdbuf();
      std::optional<InteractionScript> script = decodeScript(bytes.str(), key);
      // A script that does not fit the session (zones, entities) is as good as corrupt.
      if (script && script->entityCount == static_cast<int>(session.entities.size()) &&
          script->lastTick == session.lastTick()) {
        bool fits = true;
        for (const LocationChange& move : script->moves) {
          fits = fits && move.zone < static_cast<int32_t>(session.zones.size()) &&
                 move.from < static_cast<int32_t>(session.zones.size());
        }
        if (fits) {
          result.script = std::move(*script);
          result.fromCache = true;
          return result;
        }
      }
    }
  }
  result.script = buildInteractionScript(session, profile, key);
  if (cached) {
    try {
      std::filesystem::create_directories(cache.dir);
      writeFileAtomically(path, encodeScript(result.script));
    } catch (const std::exception& error) {
      result.warning =
          "cannot cache the interaction script in " + cache.dir.string() + ": " + error.what();
    }
  }
  return result;
}

}  // namespace gamecomic::scener
