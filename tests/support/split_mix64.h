// SPDX-License-Identifier: MIT
// A small seeded generator (SplitMix64), so test inputs are the same on every
// platform and independent of the code under test's own hash.
#pragma once

#include <cstdint>

namespace fpo_test {

struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double unit() { return static_cast<double>(next() >> 11) * 0x1p-53; }  // [0,1)
};

}  // namespace fpo_test
