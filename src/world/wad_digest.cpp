#include "world/wad_digest.h"

#include <openssl/evp.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <memory>
#include <vector>

#include "world/map.h"
#include "world/wad.h"
#include "world/wad_search.h"

namespace gamecomic::world {

namespace {

struct ContextDeleter {
  void operator()(EVP_MD_CTX* context) const { EVP_MD_CTX_free(context); }
};

std::string lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

std::string wadSha1(const std::filesystem::path& wad) {
  std::ifstream in(wad, std::ios::binary);
  if (!in) throw InputError({wad.string(), 0}, std::string("cannot read: ") + std::strerror(errno));
  const std::unique_ptr<EVP_MD_CTX, ContextDeleter> context(EVP_MD_CTX_new());
  if (!context || EVP_DigestInit_ex(context.get(), EVP_sha1(), nullptr) != 1)
    throw std::runtime_error("OpenSSL cannot compute SHA-1");
  std::vector<char> buffer(1 << 20);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto got = static_cast<size_t>(in.gcount());
    if (got > 0 && EVP_DigestUpdate(context.get(), buffer.data(), got) != 1)
      throw std::runtime_error("OpenSSL cannot compute SHA-1");
  }
  if (in.bad()) throw InputError({wad.string(), 0}, "cannot read the whole file");
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_DigestFinal_ex(context.get(), digest, &length) != 1)
    throw std::runtime_error("OpenSSL cannot compute SHA-1");
  static const char kHex[] = "0123456789abcdef";
  std::string text;
  for (unsigned int i = 0; i < length; ++i) {
    text += kHex[digest[i] >> 4];
    text += kHex[digest[i] & 0xF];
  }
  return text;
}

void checkWadDigest(const std::filesystem::path& wad, const std::string& expected,
                    const FileLoc& where) {
  if (expected.empty()) return;
  const std::string actual = wadSha1(wad);
  if (lowercase(expected) == actual) return;
  throw InputError(where, "the log was played in a WAD whose SHA-1 is " + expected + ", but " +
                              wad.string() + " has SHA-1 " + actual +
                              ": another release or a changed file, whose maps may differ; give "
                              "the WAD the log was played in (--wad), or --any-wad to go on");
}

std::filesystem::path wadOfSession(const Session& session, const std::filesystem::path& logPath,
                                   const std::filesystem::path& given, bool anyWad) {
  const FileLoc where = session.locate(session.world.loc);
  if (given.empty() && session.world.wad.empty())
    throw InputError(where, "<world> names no wad; give --wad PATH");
  const std::filesystem::path wad =
      !given.empty() ? given : findWad(session.world.wad, logPath.parent_path(), where);
  if (!anyWad) checkWadDigest(wad, session.world.wadSha1, where);
  requireMap(Wad::open(wad), session.world.map, where);
  return wad;
}

}  // namespace gamecomic::world
