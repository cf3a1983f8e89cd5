// SPDX-License-Identifier: GPL-3.0-or-later
// Multi-jittered point sets of n = m^2 points: n-rooks (one point in every
// 1/n column and row) and one point in every cell of the m x m grid, as in
// correlated multi-jittered sampling (A. Kensler, "Correlated Multi-Jittered
// Sampling", Pixar technical memo 13-01, 2013). Here the structure is kept
// while the points are spaced apart: the render benchmark's "mj-spaced" sets.
//
// A multi-jittered set is fixed, up to the offsets inside its 1/n cells, by
// the fine column cx and row cy of each point: cx / m is the coarse column,
// cx mod m the fine offset inside it (the same for y). The randomisation the
// benchmark serves these sets with (render_sampler.h, "+mj") shifts the
// coarse and fine parts separately, x' = ((cx/m + a) mod m) m +
// (cx mod m + b) mod m, so the set a pixel sees is one of the m^2 variants
// (b_x, b_y) up to a toroidal shift by whole coarse cells.
//
// Construction (our own): start from a random multi-jittered set (Chiu,
// Shirley and Wang's, every coarse column and row its own permutation:
// cx = i m + s_i(j), cy = j m + t_j(i) for coarse cell (i, j)); then sweep the points in a random
// order and move each to its best position among those that keep both
// properties: trade its fine x offset with any point of its coarse column and
// its fine y offset with any point of its coarse row (m^2 choices, itself
// included). "Best" is the lowest repulsion energy summed over pairs and over
// a grid of variants (b_x, b_y) (every variant for m <= 4, every (m/4)-th
// otherwise): sum exp(-d^2 / (2 s^2)), d the toroidal distance of the cells'
// centres, s = 1 / (2 sqrt(n)). A sweep that improves nothing ends it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/index_permutation.h"
#include "torus/point.h"

namespace fpo::gen::analysis {

// The fine cells of a multi-jittered set: point k is in column cx[k], row cy[k].
struct MultiJitteredCells {
  std::uint32_t m = 0;  // n = m * m
  std::vector<std::uint32_t> cx, cy;
};

// The side m with m * m = n, or 0 when n is not a square.
inline std::uint32_t square_side(std::uint32_t n) {
  std::uint32_t m = 0;
  while ((m + 1) * (m + 1) <= n) ++m;
  return m * m == n ? m : 0;
}

// The cells of `set` when it is multi-jittered (n = m^2, n-rooks, one point
// per m x m cell); m = 0 otherwise.
inline MultiJitteredCells multi_jittered_cells(const PointList& set) {
  MultiJitteredCells cells;
  const auto n = static_cast<std::uint32_t>(set.size());
  const std::uint32_t m = square_side(n);
  if (m == 0) return cells;
  std::vector<char> column(n, 0), row(n, 0), coarse(n, 0);
  for (const Point2& p : set) {
    const auto x = std::min<std::uint32_t>(static_cast<std::uint32_t>(p.x * n), n - 1);
    const auto y = std::min<std::uint32_t>(static_cast<std::uint32_t>(p.y * n), n - 1);
    if (column[x]++ || row[y]++ || coarse[(x / m) * m + y / m]++) return {};
    cells.cx.push_back(x);
    cells.cy.push_back(y);
  }
  cells.m = m;
  return cells;
}

namespace multi_jittered_detail {

class Energy {
 public:
  explicit Energy(std::uint32_t m) : m_(m), n_(m * m), kernel_(static_cast<std::size_t>(n_) * n_) {
    const double s = 0.5 / m, inv = 1.0 / (2 * s * s);
    for (std::uint32_t dx = 0; dx < n_; ++dx)
      for (std::uint32_t dy = 0; dy < n_; ++dy) {
        const double ex = std::min(dx, n_ - dx) / static_cast<double>(n_);
        const double ey = std::min(dy, n_ - dy) / static_cast<double>(n_);
        kernel_[std::size_t{dx} * n_ + dy] = std::exp(-(ex * ex + ey * ey) * inv);
      }
    const std::uint32_t step = m <= 4 ? 1 : m / 4;
    for (std::uint32_t b = 0; b < m; b += step) shifts_.push_back(b);
  }
  // The variants' energy between points a and b.
  double pair(const MultiJitteredCells& c, std::size_t a, std::size_t b) const {
    double e = 0;
    for (const std::uint32_t bx : shifts_) {
      const std::uint32_t dx = (shifted(c.cx[a], bx) + n_ - shifted(c.cx[b], bx)) % n_;
      for (const std::uint32_t by : shifts_) {
        const std::uint32_t dy = (shifted(c.cy[a], by) + n_ - shifted(c.cy[b], by)) % n_;
        e += kernel_[std::size_t{dx} * n_ + dy];
      }
    }
    return e;
  }
  // The energy of the pairs with at least one point in `moved`.
  double touching(const MultiJitteredCells& c, const std::vector<std::size_t>& moved) const {
    double e = 0;
    for (std::size_t i = 0; i < moved.size(); ++i)
      for (std::size_t b = 0; b < c.cx.size(); ++b) {
        const auto earlier = std::find(moved.begin(), moved.begin() + static_cast<std::ptrdiff_t>(i), b);
        if (b != moved[i] && earlier == moved.begin() + static_cast<std::ptrdiff_t>(i)) e += pair(c, moved[i], b);
      }
    return e;
  }

 private:
  std::uint32_t shifted(std::uint32_t c, std::uint32_t b) const { return c - c % m_ + (c % m_ + b) % m_; }
  std::uint32_t m_, n_;
  std::vector<double> kernel_;
  std::vector<std::uint32_t> shifts_;
};

// Moves point p to its best position (above); true when it moved.
inline bool move_point(MultiJitteredCells& c, std::size_t p, const Energy& energy) {
  const std::uint32_t m = c.m;
  std::vector<std::size_t> column, row;
  for (std::size_t q = 0; q < c.cx.size(); ++q) {
    if (c.cx[q] / m == c.cx[p] / m) column.push_back(q);
    if (c.cy[q] / m == c.cy[p] / m) row.push_back(q);
  }
  const auto moved_of = [&](std::size_t q, std::size_t r) {
    std::vector<std::size_t> moved = {p};
    if (q != p) moved.push_back(q);
    if (r != p && r != q) moved.push_back(r);
    return moved;
  };
  double best_change = 0;
  std::size_t best_q = p, best_r = p;
  for (const std::size_t q : column)
    for (const std::size_t r : row) {
      if (q == p && r == p) continue;
      const std::vector<std::size_t> moved = moved_of(q, r);
      const double before = energy.touching(c, moved);
      std::swap(c.cx[p], c.cx[q]);
      std::swap(c.cy[p], c.cy[r]);
      const double change = energy.touching(c, moved) - before;
      std::swap(c.cy[p], c.cy[r]);
      std::swap(c.cx[p], c.cx[q]);
      if (change < best_change - 1e-12 * before) {
        best_change = change;
        best_q = q;
        best_r = r;
      }
    }
  if (best_q == p && best_r == p) return false;
  std::swap(c.cx[p], c.cx[best_q]);
  std::swap(c.cy[p], c.cy[best_r]);
  return true;
}

}  // namespace multi_jittered_detail

// A spaced multi-jittered set of n = m^2 points (above), the points at their
// cells' centres; the same (n, seed, sweeps) give the same set. Throws
// std::invalid_argument when n is not a square >= 4.
inline PointList mj_spaced_set(std::uint32_t n, std::uint64_t seed, int max_sweeps = 12) {
  const std::uint32_t m = square_side(n);
  if (m < 2) throw std::invalid_argument("mj-spaced sets need a square n >= 4, not " + std::to_string(n));
  MultiJitteredCells c;
  c.m = m;
  const std::uint64_t key = splitmix_finalize(seed + 0x6a09e667f3bcc909ull);
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t i = k % m, j = k / m;
    c.cx.push_back(i * m + permute_index(j, m, splitmix_finalize(key ^ (2 * i + 1))));
    c.cy.push_back(j * m + permute_index(i, m, splitmix_finalize(key ^ (2 * j + 2))));
  }
  const multi_jittered_detail::Energy energy(m);
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    bool moved = false;
    for (std::uint32_t k = 0; k < n; ++k)
      moved |= multi_jittered_detail::move_point(c, permute_index(k, n, key + 3 + sweep), energy);
    if (!moved) break;
  }
  PointList points;
  for (std::uint32_t k = 0; k < n; ++k) points.push_back({(c.cx[k] + 0.5) / n, (c.cy[k] + 0.5) / n});
  return points;
}

}  // namespace fpo::gen::analysis
