// SPDX-License-Identifier: MIT
// The balance of every prefix of a point sequence on the unit torus: how far
// the first m points, for every m = 2 .. n, miss their share of the halves
// and quarters of the square, in standard deviations of that share for m
// uniform random points. One implementation for the generator (the store's
// point_order.worst_prefix_balance), the sampler (which prefixes it serves)
// and the tests. Definition and bound: docs/progressive.md, "Prefix balance".
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace fpo::detail {

// The largest worst_prefix_balance a sequence may have for the sampler to
// serve its prefixes. Uniform random points exceed it about once in a
// thousand: measured P(worst > 5) = 0.0007 to 0.0015 for n = 64 to 65536
// (10000 trials per n up to 4096, 1000 to 2000 above), and the 99th
// percentile of their worst prefix balance is 4.3 to 4.7 (4.65 at n = 2^18).
// It grows like the maximum of a random walk's z-score over its length,
// about 0.1 per factor 4 in n: extrapolated, the 99th percentile reaches 5
// near n = 2^24. A sequence above it misses a half or a quarter of the
// square at some prefix by more than 5 standard deviations of random points.
inline constexpr double kPrefixBalanceBound = 5.0;

// |count - m p| / sqrt(m p (1 - p)): the z-score of `count` points of m in a
// region of area p, under m uniform random points.
inline double balance_deviation(double count, double m, double p) noexcept {
  return std::fabs(count - m * p) / std::sqrt(m * p * (1.0 - p));
}

// Bit s set: the point lies in the first part of half-split s, the splits
// x < 1/2, 1/4 <= x < 3/4, y < 1/2, 1/4 <= y < 3/4 (the axis splits at 0 and
// 1/2 and their toroidal rotations by 1/4).
inline unsigned balance_halves(double x, double y) noexcept {
  return (x < 0.5 ? 1u : 0u) | (x >= 0.25 && x < 0.75 ? 2u : 0u) | (y < 0.5 ? 4u : 0u) |
         (y >= 0.25 && y < 0.75 ? 8u : 0u);
}

// Adds points one at a time and keeps, for the prefix so far, the count of
// the first part of each of the 4 half-splits (area 1/2; the second part's
// deviation is the same) and of each of the 16 quarters, the 2 x 2 cells of
// the 4 grids that an x-split and a y-split make (area 1/4): O(1) per point,
// O(n) for every prefix of n points.
class PrefixBalance {
 public:
  // Adds (x, y) in [0,1)^2; returns current() of the longer prefix.
  double add(double x, double y) noexcept {
    const unsigned h = balance_halves(x, y);
    for (unsigned s = 0; s < 4; ++s) half_[s] += (h >> s) & 1u;
    for (unsigned sx = 0; sx < 2; ++sx)
      for (unsigned sy = 0; sy < 2; ++sy) {
        const unsigned cell = ((h >> sx) & 1u) * 2 + ((h >> (2 + sy)) & 1u);
        ++quarter_[(sx * 2 + sy) * 4 + cell];
      }
    ++m_;
    const double deviation = current();
    if (m_ >= 2 && deviation > worst_) worst_ = deviation, worst_m_ = m_;
    return deviation;
  }
  // The largest balance_deviation() over the halves and quarters of the
  // prefix of size() points (0 before the first).
  double current() const noexcept {
    if (m_ == 0) return 0;
    const double m = m_;
    double deviation = 0;
    for (const uint32_t c : half_) deviation = std::max(deviation, balance_deviation(c, m, 0.5));
    for (const uint32_t c : quarter_) deviation = std::max(deviation, balance_deviation(c, m, 0.25));
    return deviation;
  }
  uint32_t size() const noexcept { return m_; }
  // The worst prefix balance: the maximum of current() over the prefixes
  // m = 2 .. size() (0 below 2 points).
  double worst() const noexcept { return worst_; }
  // The smallest m where worst() is reached (0 below 2 points).
  uint32_t worst_m() const noexcept { return worst_m_; }

 private:
  uint32_t m_ = 0;
  uint32_t half_[4] = {};
  uint32_t quarter_[16] = {};  // grid (sx, sy) at 4 (2 sx + sy), cell (first x part, first y part) within
  double worst_ = 0;
  uint32_t worst_m_ = 0;
};

// The worst prefix balance of the points xy[2 order[i]], xy[2 order[i] + 1],
// i = 0 .. count-1 (`order` NULL: the points as they come). T: float or
// double coordinates; the order's indices are the caller's to check.
template <class T, class Index>
PrefixBalance prefix_balance(const T* xy, const Index* order, uint64_t count) noexcept {
  PrefixBalance balance;
  for (uint64_t i = 0; i < count; ++i) {
    const uint64_t at = order != nullptr ? static_cast<uint64_t>(order[i]) : i;
    balance.add(static_cast<double>(xy[2 * at]), static_cast<double>(xy[2 * at + 1]));
  }
  return balance;
}

}  // namespace fpo::detail
