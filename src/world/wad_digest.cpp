#include "world/wad_digest.h"

#include <openssl/evp.h>

#include <cctype>
#include <stdexcept>

#include "core/atomic_file.h"
#include "world/map.h"
#include "world/wad.h"
#include "world/wad_search.h"

namespace gamecomic::world {

namespace {

std::string lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string sha1Hex(const void* data, size_t size) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(data, size, digest, &length, EVP_sha1(), nullptr) != 1)
    throw std::runtime_error("OpenSSL cannot compute SHA-1");
  static const char kHex[] = "0123456789abcdef";
  std::string text;
  for (unsigned int i = 0; i < length; ++i) {
    text += kHex[digest[i] >> 4];
    text += kHex[digest[i] & 0xF];
  }
  return text;
}

}  // namespace

std::string wadSha1(const Wad& wad) {
  return sha1Hex(wad.contents().data(), wad.contents().size());
}

std::string wadSha1(const std::filesystem::path& file) {
  const std::string bytes = readWholeFile(file);
  return sha1Hex(bytes.data(), bytes.size());
}

Wad wadOfSession(const Session& session, const std::filesystem::path& logPath,
                 const std::filesystem::path& given, bool anyWad) {
  const FileLoc where = session.locate(session.world.loc);
  if (given.empty() && session.world.wad.empty())
    throw InputError(where, "<world> names no wad; give --wad PATH");
  const std::filesystem::path path =
      !given.empty() ? given : findWad(session.world.wad, logPath.parent_path(), where);
  Wad wad = Wad::open(path);
  const std::string& expected = session.world.wadSha1;
  if (!anyWad && !expected.empty()) {
    const std::string actual = wadSha1(wad);
    if (lowercase(expected) != actual) {
      throw InputError(where, "the log was played in a WAD whose SHA-1 is " + expected + ", but " +
                                  path.string() + " has SHA-1 " + actual +
                                  ": another release or a changed file, whose maps may differ; "
                                  "give the WAD the log was played in (--wad), or --any-wad to go "
                                  "on");
    }
  }
  requireMap(wad, session.world.map, where);
  return wad;
}

}  // namespace gamecomic::world
