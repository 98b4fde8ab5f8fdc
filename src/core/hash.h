// Content hashing for cache keys: a stable 64-bit FNV-1a, the same on every platform.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace gamecomic {

class ContentHash {
 public:
  ContentHash& add(std::string_view bytes);
  ContentHash& add(uint64_t number);
  uint64_t value() const { return state_; }
  // 16 lowercase hex digits.
  std::string hex() const;

 private:
  uint64_t state_ = 0xcbf29ce484222325ULL;
};

}  // namespace gamecomic
