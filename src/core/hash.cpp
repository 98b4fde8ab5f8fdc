#include "core/hash.h"

#include <cstdio>

namespace gamecomic {

ContentHash& ContentHash::add(std::string_view bytes) {
  for (const unsigned char byte : bytes) {
    state_ ^= byte;
    state_ *= 0x100000001b3ULL;
  }
  return *this;
}

ContentHash& ContentHash::add(uint64_t number) {
  for (int i = 0; i < 8; ++i) {
    state_ ^= (number >> (8 * i)) & 0xffu;
    state_ *= 0x100000001b3ULL;
  }
  return *this;
}

std::string ContentHash::hex() const {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(state_));
  return buffer;
}

}  // namespace gamecomic
