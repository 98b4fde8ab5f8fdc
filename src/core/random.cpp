#include "core/random.h"

#include <cassert>

namespace gamecomic {

Rng::Rng(uint64_t seed, uint64_t stream) : increment_((stream << 1u) | 1u) {
  next();
  state_ += seed;
  next();
}

uint32_t Rng::next() {
  const uint64_t old = state_;
  state_ = old * 6364136223846793005ULL + increment_;
  const auto xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
  const auto rot = static_cast<uint32_t>(old >> 59u);
  return (xorshifted >> rot) | (xorshifted << ((-rot) & 31u));
}

double Rng::uniform(double lo, double hi) {
  // 53 random bits make a double in [0, 1). The two draws are sequenced: the order in which
  // operands are evaluated is unspecified, and the numbers must not depend on the compiler.
  const uint64_t high = next();
  const uint64_t low = next();
  const uint64_t bits = (high << 21) ^ (low >> 11);
  const double unit =
      static_cast<double>(bits & ((1ULL << 53) - 1)) / static_cast<double>(1ULL << 53);
  return lo + (hi - lo) * unit;
}

int64_t Rng::uniformInt(int64_t lo, int64_t hi) {
  assert(lo <= hi);
  const uint64_t range = static_cast<uint64_t>(hi - lo) + 1;
  const auto draw = [this] {
    const uint64_t high = next();
    return (high << 32) | next();
  };
  if (range == 0) return static_cast<int64_t>(draw());
  const uint64_t limit = UINT64_MAX - UINT64_MAX % range;
  uint64_t value;
  do {
    value = draw();
  } while (value >= limit);
  return lo + static_cast<int64_t>(value % range);
}

}  // namespace gamecomic
