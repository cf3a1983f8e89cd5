// SPDX-License-Identifier: GPL-3.0-or-later
#include "order/lattice_start.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "torus/random_points.h"

namespace fpo::gen {

namespace {

// The level of lattice site (i, j) of an s x s grid: the largest t such that
// it lies in L_t, where L_2u = (2^u Z)^2 and L_2u+1 = the sites of L_2u whose
// (i + j) / 2^u is even (|L_t| = s^2 / 2^t).
int site_level(std::uint32_t i, std::uint32_t j, std::uint32_t s) {
  int level = 0;
  for (int t = 1;; ++t) {
    const std::uint32_t m = 1u << (t / 2);
    if (m > s) return level;
    const bool in = i % m == 0 && j % m == 0 && (t % 2 == 0 || (i / m + j / m) % 2 == 0);
    if (!in) return level;
    level = t;
  }
}

}  // namespace

bool has_lattice_start(std::uint32_t n) { return n >= 4 && (n & (n - 1)) == 0; }

PointList lattice_start(std::uint32_t n, std::uint64_t seed, double jitter) {
  if (!has_lattice_start(n))
    throw std::invalid_argument("the lattice start needs n a power of two >= 4 (got " + std::to_string(n) + ")");
  int log2n = 0;
  while ((1u << log2n) < n) ++log2n;
  const bool half = log2n % 2 == 1;  // n = 2 * 4^k: the checkerboard of the 2^(k+1) grid
  const std::uint32_t s = 1u << ((log2n + 1) / 2);
  const double h = 1.0 / s;
  const std::uint64_t key = seed ^ 0x6c61747469636573ULL;  // "lattices": apart from the uniform start's stream
  const double ox = to_unit_double(hash_mix(key, 0, 2)), oy = to_unit_double(hash_mix(key, 0, 3));
  struct Site {
    int level;
    std::uint32_t index;
    Point2 at;
  };
  std::vector<Site> sites;
  sites.reserve(n);
  for (std::uint32_t i = 0; i < s; ++i)
    for (std::uint32_t j = 0; j < s; ++j) {
      if (half && (i + j) % 2 == 1) continue;
      const auto index = static_cast<std::uint32_t>(sites.size());
      double jx = 0, jy = 0;
      // Rejection sampling of the unit disc, each try its own hash draws.
      for (std::uint64_t draw = 0;; ++draw) {
        jx = 2 * to_unit_double(hash_mix(key, std::uint64_t{index} * 64 + draw, 0)) - 1;
        jy = 2 * to_unit_double(hash_mix(key, std::uint64_t{index} * 64 + draw, 1)) - 1;
        if (jx * jx + jy * jy <= 1 || draw == 63) break;
      }
      sites.push_back(
          {site_level(i, j, s), index, {wrap01(ox + (i + jitter * jx) * h), wrap01(oy + (j + jitter * jy) * h)}});
    }
  // Coarsest first; within a level the grid order (order_within_levels() later
  // puts each level in farthest-point order).
  std::stable_sort(sites.begin(), sites.end(), [](const Site& a, const Site& b) { return a.level > b.level; });
  PointList out;
  out.reserve(n);
  for (const Site& site : sites) out.push_back(site.at);
  return out;
}

}  // namespace fpo::gen
