// A seeded random generator that gives the same numbers with every standard library.
//
// std::uniform_*_distribution differ between libstdc++ and libc++, so a book made from the
// same seed would differ; this generator (PCG32, O'Neill 2014) and its own mappings do not.
#pragma once

#include <cstdint>

namespace gamecomic {

class Rng {
 public:
  explicit Rng(uint64_t seed, uint64_t stream = 0x5851f42d4c957f2dULL);

  uint32_t next();
  // A real number in [lo, hi).
  double uniform(double lo, double hi);
  // An integer in [lo, hi], without modulo bias. REQUIRES: lo <= hi.
  int64_t uniformInt(int64_t lo, int64_t hi);
  // True with probability p.
  bool chance(double p) { return uniform(0.0, 1.0) < p; }

 private:
  uint64_t state_ = 0;
  uint64_t increment_ = 0;
};

}  // namespace gamecomic
