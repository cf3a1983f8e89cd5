// SPDX-License-Identifier: MIT
// Image-plane tiles: a per-pixel index of one set over T x T pixels.
//
// Points are counting-sorted by tile pixel (stable, so each pixel keeps set
// order) and stored pixel-local. A shifted query follows the pixel-wise
// definition in fpo.h: with the shift split into whole pixels a and a
// fraction f < 1, a destination column takes the points of source column
// (c - a) with lx + f < 1 and of column (c - a - 1) with lx + f >= 1. Every
// point passes exactly one of those tests, so each lands in one pixel.
#include <limits>
#include <memory>
#include <vector>

#include "internal.h"
#include "set.h"

struct fpo_tile {
  uint32_t size = 0;             // T
  std::vector<uint32_t> start;   // T*T + 1 offsets, pixel (cx, cy) at cy*T + cx
  std::vector<double> local;     // 2n pixel-local coordinates, pixel order
  std::vector<float> local_f32;  // the same as floats below 1
  std::vector<uint32_t> index;   // position in the set of each sorted point
  size_t max_samples = 0;
};

namespace {

using fpo::internal::kBelowOne;

// Pixel coordinate of c in [0,1) over T pixels, and the local position.
inline uint32_t pixel_of(double c, uint32_t T, double& local) {
  const double t = c * static_cast<double>(T);
  uint32_t p = static_cast<uint32_t>(t);
  if (p >= T)  // c * T rounded up to T
    p = T - 1;
  local = t - static_cast<double>(p);  // exact: t and p are within a factor 2
  if (local >= 1.0) local = kBelowOne;
  return p;
}

// The largest point count of any 2 x 2 block of distinct pixels (toroidal).
size_t max_block(const fpo_tile& tile) {
  const uint32_t T = tile.size;
  size_t best = 0;
  for (uint32_t cy = 0; cy < T; ++cy)
    for (uint32_t cx = 0; cx < T; ++cx) {
      const uint32_t xs[2] = {cx, (cx + 1) % T}, ys[2] = {cy, (cy + 1) % T};
      const int nx = T > 1 ? 2 : 1, ny = T > 1 ? 2 : 1;
      size_t sum = 0;
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const size_t c = size_t{ys[j]} * T + xs[i];
          sum += tile.start[c + 1] - tile.start[c];
        }
      best = std::max(best, sum);
    }
  return best;
}

// A whole-pixel part a in [0, T) and a fraction f in [0,1) of shift u.
inline void split_shift(double u, uint32_t T, uint32_t& a, double& f) {
  const double t = fpo::internal::reduce_unit(u) * static_cast<double>(T);
  a = static_cast<uint32_t>(t);
  if (a >= T) {  // u just below 1 rounded to a full tile: the identity
    a = 0;
    f = 0.0;
    return;
  }
  f = t - static_cast<double>(a);  // exact, < 1
}

inline void store_point(double x, double y, double* out, size_t i) {
  out[2 * i] = x;
  out[2 * i + 1] = y;
}
inline void store_point(double x, double y, float* out, size_t i) {
  out[2 * i] = fpo::internal::to_f32_below_one(x);
  out[2 * i + 1] = fpo::internal::to_f32_below_one(y);
}

template <class Out>
int pixel_shifted(const fpo_tile* tile, uint32_t px, uint32_t py, double u, double v, Out* out, uint32_t* out_indices,
                  size_t capacity, size_t* out_count) {
  if (out_count != nullptr) *out_count = 0;
  if (tile == nullptr) return FPO_INVALID_HANDLE;
  if (out_count == nullptr || !std::isfinite(u) || !std::isfinite(v) || (out == nullptr && capacity > 0))
    return FPO_INVALID_ARGUMENT;
  const uint32_t T = tile->size;
  uint32_t a, b;
  double f, g;
  split_shift(u, T, a, f);
  split_shift(v, T, b, g);
  const uint32_t sx0 = (px % T + T - a) % T, sx1 = (sx0 + T - 1) % T;
  const uint32_t sy0 = (py % T + T - b) % T, sy1 = (sy0 + T - 1) % T;

  // The four source pixels, each with the wrap its points must show in x
  // and y. Their passing points are first compacted (branch-free: the tests
  // are coin flips to a branch predictor), then merged by set position.
  const uint32_t sxs[2] = {sx0, sx1}, sys[2] = {sy0, sy1};
  size_t begin[4], size[4], total = 0;
  for (int r = 0; r < 4; ++r) {
    const size_t c = size_t{sys[r / 2]} * T + sxs[r % 2];
    begin[r] = tile->start[c];
    size[r] = tile->start[c + 1] - begin[r];
    total += size[r];
  }
  constexpr size_t kStack = 256;
  uint32_t stack_buf[kStack + 4];
  std::vector<uint32_t> heap_buf;
  uint32_t* buf = stack_buf;
  if (total > kStack) {
    heap_buf.resize(total + 4);
    buf = heap_buf.data();
  }
  const double* local = tile->local.data();
  const uint32_t* index = tile->index.data();
  uint32_t *head[4], *tail[4];
  uint32_t* w = buf;
  for (int r = 0; r < 4; ++r) {
    const bool wrap_x = r % 2 == 1, wrap_y = r / 2 == 1;
    head[r] = w;
    for (size_t i = begin[r], e = begin[r] + size[r]; i < e; ++i) {
      *w = static_cast<uint32_t>(i);
      w += ((local[2 * i] + f >= 1.0) == wrap_x) & ((local[2 * i + 1] + g >= 1.0) == wrap_y);
    }
    tail[r] = w;
  }

  // Merge; past capacity, only count.
  size_t count = 0;
  for (;;) {
    int next = -1;
    uint32_t best = 0;
    for (int r = 0; r < 4; ++r)
      if (head[r] != tail[r] && (next < 0 || index[*head[r]] < best)) {
        next = r;
        best = index[*head[r]];
      }
    if (next < 0) break;
    const size_t i = *head[next]++;
    if (count < capacity) {
      double x = local[2 * i] + f, y = local[2 * i + 1] + g;
      x = x >= 1.0 ? x - 1.0 : x;  // exact, and < 1 because x < 2
      y = y >= 1.0 ? y - 1.0 : y;
      store_point(x, y, out, count);
      if (out_indices != nullptr) out_indices[count] = best;
    }
    ++count;
  }
  *out_count = count;
  return count <= capacity ? FPO_OK : FPO_BUFFER_TOO_SMALL;
}

template <class T>
int pixel(const fpo_tile* tile, uint32_t px, uint32_t py, std::vector<T> fpo_tile::*coords, const T** out_points,
          const uint32_t** out_indices, size_t* out_count) {
  if (out_points != nullptr) *out_points = nullptr;
  if (out_indices != nullptr) *out_indices = nullptr;
  if (out_count != nullptr) *out_count = 0;
  if (tile == nullptr) return FPO_INVALID_HANDLE;
  if (out_points == nullptr || out_count == nullptr) return FPO_INVALID_ARGUMENT;
  const size_t c = size_t{py % tile->size} * tile->size + px % tile->size;
  const size_t first = tile->start[c];
  *out_points = (tile->*coords).data() + 2 * first;
  if (out_indices != nullptr) *out_indices = tile->index.data() + first;
  *out_count = tile->start[c + 1] - first;
  return FPO_OK;
}

}  // namespace

extern "C" int fpo_tile_create(const fpo_set* set, uint32_t tile_size, fpo_tile** out_tile) {
  if (out_tile != nullptr) *out_tile = nullptr;
  if (set == nullptr) return FPO_INVALID_HANDLE;
  if (out_tile == nullptr || tile_size < 1 || tile_size > FPO_TILE_MAX_SIZE) return FPO_INVALID_ARGUMENT;
  try {
    auto tile = std::make_unique<fpo_tile>();
    const uint32_t T = tile_size;
    const size_t n = set->points.size() / 2;
    if (n > std::numeric_limits<uint32_t>::max()) return FPO_INVALID_ARGUMENT;
    tile->size = T;
    tile->start.assign(size_t{T} * T + 1, 0);
    std::vector<uint32_t> cell(n);
    std::vector<double> local(2 * n);
    for (size_t i = 0; i < n; ++i) {
      const uint32_t cx = pixel_of(set->points[2 * i], T, local[2 * i]);
      const uint32_t cy = pixel_of(set->points[2 * i + 1], T, local[2 * i + 1]);
      cell[i] = cy * T + cx;
      ++tile->start[cell[i] + 1];
    }
    for (size_t c = 0; c + 1 < tile->start.size(); ++c) tile->start[c + 1] += tile->start[c];
    tile->local.resize(2 * n);
    tile->local_f32.resize(2 * n);
    tile->index.resize(n);
    std::vector<uint32_t> fill(tile->start.begin(), tile->start.end() - 1);
    for (size_t i = 0; i < n; ++i) {  // in set order: a stable sort
      const size_t k = fill[cell[i]]++;
      for (size_t d = 0; d < 2; ++d) {
        tile->local[2 * k + d] = local[2 * i + d];
        tile->local_f32[2 * k + d] = fpo::internal::to_f32_below_one(local[2 * i + d]);
      }
      tile->index[k] = static_cast<uint32_t>(i);
    }
    tile->max_samples = max_block(*tile);
    *out_tile = tile.release();
    return FPO_OK;
  } catch (const std::bad_alloc&) {
    return FPO_OUT_OF_MEMORY;
  } catch (...) {
    return FPO_INTERNAL;
  }
}

extern "C" void fpo_tile_destroy(fpo_tile* tile) { delete tile; }

extern "C" uint32_t fpo_tile_size(const fpo_tile* tile) { return tile != nullptr ? tile->size : 0; }

extern "C" size_t fpo_tile_max_samples(const fpo_tile* tile) { return tile != nullptr ? tile->max_samples : 0; }

extern "C" int fpo_tile_pixel(const fpo_tile* tile, uint32_t px, uint32_t py, const double** out_points,
                              const uint32_t** out_indices, size_t* out_count) {
  return pixel(tile, px, py, &fpo_tile::local, out_points, out_indices, out_count);
}

extern "C" int fpo_tile_pixel_f32(const fpo_tile* tile, uint32_t px, uint32_t py, const float** out_points,
                                  const uint32_t** out_indices, size_t* out_count) {
  return pixel(tile, px, py, &fpo_tile::local_f32, out_points, out_indices, out_count);
}

extern "C" int fpo_tile_pixel_shifted(const fpo_tile* tile, uint32_t px, uint32_t py, double u, double v, double* out,
                                      uint32_t* out_indices, size_t capacity, size_t* out_count) {
  return pixel_shifted(tile, px, py, u, v, out, out_indices, capacity, out_count);
}

extern "C" int fpo_tile_pixel_shifted_f32(const fpo_tile* tile, uint32_t px, uint32_t py, double u, double v,
                                          float* out, uint32_t* out_indices, size_t capacity, size_t* out_count) {
  return pixel_shifted(tile, px, py, u, v, out, out_indices, capacity, out_count);
}
