// SPDX-License-Identifier: MIT
// Exact toroidal mindist statistics.
//
// Points are bucketed into a uniform G x G grid (about two points per cell)
// and each point searches rings of cells around its own until the distance
// to the nearest unsearched cell proves that no closer point exists. The
// squared distances come from torus_dist2(), and only the minimum is rooted,
// so every result equals that of a brute-force loop over the same formula.
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "internal.h"

namespace {

using fpo::internal::torus_dist2;

// Points sorted by cell (a counting sort), so each cell is a contiguous run.
struct Grid {
  size_t g = 1;                 // cells per axis
  std::vector<size_t> start;    // g*g + 1 offsets into xy/index
  std::vector<double> xy;       // interleaved coordinates, in cell order
  std::vector<size_t> index;    // original index of each sorted point
  std::vector<size_t> cell_of;  // cell of each sorted point
};

size_t cell_coord(double c, size_t g) {
  // c < 1, but c * g may still round up to g.
  size_t k = static_cast<size_t>(c * static_cast<double>(g));
  return k < g ? k : g - 1;
}

Grid build_grid(const double* points, size_t n) {
  Grid grid;
  grid.g = static_cast<size_t>(std::sqrt(static_cast<double>(n) / 2.0));
  if (grid.g < 1) grid.g = 1;
  const size_t g = grid.g;
  const size_t cells = g * g;

  std::vector<size_t> cell(n);
  grid.start.assign(cells + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    cell[i] = cell_coord(points[2 * i + 1], g) * g + cell_coord(points[2 * i], g);
    ++grid.start[cell[i] + 1];
  }
  for (size_t c = 0; c < cells; ++c) grid.start[c + 1] += grid.start[c];

  grid.xy.resize(2 * n);
  grid.index.resize(n);
  grid.cell_of.resize(n);
  std::vector<size_t> fill(grid.start.begin(), grid.start.end() - 1);
  for (size_t i = 0; i < n; ++i) {
    const size_t k = fill[cell[i]]++;
    grid.xy[2 * k] = points[2 * i];
    grid.xy[2 * k + 1] = points[2 * i + 1];
    grid.index[k] = i;
    grid.cell_of[k] = cell[i];
  }
  return grid;
}

// Lowers `best` to the nearest squared distance from sorted point k to any
// other point of cell (cx, cy). Stops at a coincident point: nothing is
// nearer than 0, and without the stop n coincident points, all in one cell,
// would cost n^2 distances.
inline void scan_cell(const Grid& grid, size_t k, size_t cx, size_t cy, double& best) {
  const double x = grid.xy[2 * k], y = grid.xy[2 * k + 1];
  const size_t c = cy * grid.g + cx;
  for (size_t j = grid.start[c], end = grid.start[c + 1]; j < end && best > 0.0; ++j) {
    if (j == k) continue;
    const double d2 = torus_dist2(x, y, grid.xy[2 * j], grid.xy[2 * j + 1]);
    if (d2 < best) best = d2;
  }
}

// Cell coordinate a + offset, wrapped onto the torus (|offset| < g).
inline size_t wrap(size_t a, ptrdiff_t offset, size_t g) {
  const ptrdiff_t v = static_cast<ptrdiff_t>(a) + offset;
  const ptrdiff_t gg = static_cast<ptrdiff_t>(g);
  return static_cast<size_t>(v < 0 ? v + gg : (v >= gg ? v - gg : v));
}

// The squared distance from sorted point k to its nearest other point.
double nearest_dist2(const Grid& grid, size_t k) {
  const size_t g = grid.g;
  const size_t cx = grid.cell_of[k] % g, cy = grid.cell_of[k] / g;
  const double h = 1.0 / static_cast<double>(g);
  double best = std::numeric_limits<double>::infinity();

  scan_cell(grid, k, cx, cy, best);
  for (size_t r = 1; best > 0.0; ++r) {
    if (2 * r + 1 >= g) {
      // Ring r would wrap onto cells already seen: everything is near.
      for (size_t y = 0; y < g; ++y)
        for (size_t x = 0; x < g; ++x) scan_cell(grid, k, x, y, best);
      return best;
    }
    const ptrdiff_t s = static_cast<ptrdiff_t>(r);
    for (ptrdiff_t d = -s; d <= s; ++d) {  // top and bottom rows
      scan_cell(grid, k, wrap(cx, d, g), wrap(cy, -s, g), best);
      scan_cell(grid, k, wrap(cx, d, g), wrap(cy, s, g), best);
    }
    for (ptrdiff_t d = -s + 1; d <= s - 1; ++d) {  // left and right columns
      scan_cell(grid, k, wrap(cx, -s, g), wrap(cy, d, g), best);
      scan_cell(grid, k, wrap(cx, s, g), wrap(cy, d, g), best);
    }
    // Any point outside rings 0..r lies at least r cells away on one axis.
    // The margin covers rounding in cell assignment and in the distances, so
    // the stop is safe; it is far too small to cost a ring in practice.
    const double bound = static_cast<double>(r) * h * (1.0 - 1e-9);
    if (best <= bound * bound) return best;
  }
  return best;  // 0: a coincident point
}

bool in_unit_interval(double c) { return c >= 0.0 && c < 1.0; }  // false for NaN

}  // namespace

extern "C" double fpo_d_max(size_t n) {
  if (n == 0) return 0.0;
  return std::sqrt(2.0 / (std::sqrt(3.0) * static_cast<double>(n)));
}

extern "C" int fpo_measure(const double* points, size_t n, fpo_quality* out_quality, double* local_mindist) {
  if (out_quality != nullptr) *out_quality = fpo_quality{};
  if (points == nullptr || out_quality == nullptr || n < 2 ||
      n > std::numeric_limits<size_t>::max() / (2 * sizeof(double)))
    return FPO_INVALID_ARGUMENT;
  // -0.0 compares equal to 0 and is accepted as the coordinate 0.
  for (size_t i = 0; i < 2 * n; ++i)
    if (!in_unit_interval(points[i])) return FPO_INVALID_ARGUMENT;

  try {
    const Grid grid = build_grid(points, n);
    std::vector<double> own;
    double* local = local_mindist;
    if (local == nullptr) {
      own.resize(n);
      local = own.data();
    }
    // Cell order keeps neighbouring cells hot in cache.
    double min_d2 = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < n; ++k) {
      const double d2 = nearest_dist2(grid, k);
      local[grid.index[k]] = std::sqrt(d2);
      if (d2 < min_d2) min_d2 = d2;
    }
    double sum = 0.0;  // in index order, as documented for d_avg
    for (size_t i = 0; i < n; ++i) sum += local[i];

    fpo_quality q;
    q.d_min = std::sqrt(min_d2);
    q.d_avg = sum / static_cast<double>(n);
    q.d_max = fpo_d_max(n);
    q.delta_min = q.d_min / q.d_max;
    q.delta_avg = q.d_avg / q.d_max;
    *out_quality = q;
    return FPO_OK;
  } catch (const std::bad_alloc&) {
    return FPO_OUT_OF_MEMORY;
  } catch (...) {
    return FPO_INTERNAL;
  }
}
