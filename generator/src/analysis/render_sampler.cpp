// SPDX-License-Identifier: GPL-3.0-or-later
#include "analysis/render_sampler.h"

#include <fpo/fpo.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "analysis/baselines/multi_jittered.h"
#include "analysis/baselines/owen_sobol.h"
#include "analysis/baselines/pmj02.h"
#include "analysis/index_permutation.h"
#include "torus/random_points.h"

namespace fpo::gen::analysis {
namespace {

enum : std::uint64_t {
  kSetStream = 1,
  kIndexStream = 2,
  kSymmetryStream = 3,
  kStrataStream = 4,
  kJitterStream = 5,
  kColumnStream = 6,  // cmj's column permutation; +mj's coarse shifts; +owen's x scramble
  kRowStream = 7,     // cmj's row permutation; +mj's fine shifts; +owen's y scramble
};

std::uint64_t pixel_hash(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint64_t seed) {
  return fpo_hash(px, py, dim, seed);
}

class RandomSampler final : public RenderSampler {
 public:
  explicit RandomSampler(std::uint64_t seed) : seed_(seed) {}
  Point2 sample(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t index) const override {
    const std::uint64_t h = pixel_hash(px, py, dim, seed_);
    return {hashed_unit(h, index, 0), hashed_unit(h, index, 1)};
  }

 private:
  std::uint64_t seed_;
};

class JitteredSampler final : public RenderSampler {
 public:
  JitteredSampler(std::uint32_t spp, std::uint64_t seed) : spp_(spp), side_(0), seed_(seed) {
    while (side_ * side_ < spp) ++side_;
    if (side_ * side_ != spp)
      throw std::invalid_argument("jittered sampling needs a square spp, not " + std::to_string(spp));
  }
  Point2 sample(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t index) const override {
    const std::uint64_t h = pixel_hash(px, py, dim, seed_);
    const std::uint32_t j = permute_index(index, spp_, sampler_key(h, kIndexStream));
    const double inv = 1.0 / side_;
    return {wrap01(((j % side_) + hashed_unit(h, index, 0)) * inv),
            wrap01(((j / side_) + hashed_unit(h, index, 1)) * inv)};
  }

 private:
  std::uint32_t spp_, side_;
  std::uint64_t seed_;
};

// Random n-rooks (Latin hypercube): column p of sample p, row a permutation.
class LatinSampler final : public RenderSampler {
 public:
  LatinSampler(std::uint32_t spp, std::uint64_t seed) : spp_(spp), seed_(seed) {}
  Point2 sample(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t index) const override {
    const std::uint64_t h = pixel_hash(px, py, dim, seed_);
    const std::uint32_t column = permute_index(index, spp_, sampler_key(h, kIndexStream));
    // A uniform cyclic shift after the keyed permutation: every row is
    // exactly equally likely for each column, so the estimate is unbiased.
    const std::uint64_t row_key = sampler_key(h, kRowStream);
    const std::uint32_t row =
        static_cast<std::uint32_t>((permute_index(column, spp_, row_key) + (row_key >> 32) % spp_) % spp_);
    const std::uint64_t jitter = sampler_key(h, kJitterStream);
    return {wrap01((column + hashed_unit(jitter, column, 0)) / spp_),
            wrap01((row + hashed_unit(jitter, column, 1)) / spp_)};
  }

 private:
  std::uint32_t spp_;
  std::uint64_t seed_;
};

// The largest divisor of n not above sqrt(n): cmj's columns.
std::uint32_t cmj_columns(std::uint32_t n) {
  std::uint32_t m = 1;
  for (std::uint32_t d = 1; d * d <= n; ++d)
    if (n % d == 0) m = d;
  return m;
}

// Correlated multi-jittered sampling (Kensler 2013) on m columns x r rows,
// n = m r: sample p in coarse cell (i, j) = (p mod m, p div m) at
// x = (i + (sy(j) + jx) / r) / m, y = (j + (sx(i) + jy) / m) / r, sx and sy
// one permutation of the columns and one of the rows per (pixel, dimension);
// the sample order permuted per (pixel, dimension) as Mitsuba's multijitter
// does. Kensler's own permutation hash is replaced by permute_index composed
// with a uniform cyclic shift (exactly uniform offsets).
class CmjSampler final : public RenderSampler {
 public:
  CmjSampler(std::uint32_t spp, std::uint64_t seed) : spp_(spp), columns_(cmj_columns(spp)), seed_(seed) {}
  Point2 sample(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t index) const override {
    const std::uint64_t h = pixel_hash(px, py, dim, seed_);
    const std::uint32_t rows = spp_ / columns_;
    const std::uint32_t p = permute_index(index, spp_, sampler_key(h, kIndexStream));
    const std::uint32_t i = p % columns_, j = p / columns_;
    // Each permutation followed by a uniform cyclic shift, so every fine
    // offset is exactly equally likely (unbiased estimates).
    const std::uint64_t column_key = sampler_key(h, kColumnStream), row_key = sampler_key(h, kRowStream);
    const std::uint32_t sx =
        static_cast<std::uint32_t>((permute_index(i, columns_, column_key) + (column_key >> 32) % columns_) % columns_);
    const std::uint32_t sy =
        static_cast<std::uint32_t>((permute_index(j, rows, row_key) + (row_key >> 32) % rows) % rows);
    const std::uint64_t jitter = sampler_key(h, kJitterStream);
    return {wrap01((i + (sy + hashed_unit(jitter, p, 0)) / rows) / columns_),
            wrap01((j + (sx + hashed_unit(jitter, p, 1)) / columns_) / rows)};
  }

 private:
  std::uint32_t spp_, columns_;
  std::uint64_t seed_;
};

class OwenSobolSampler final : public RenderSampler {
 public:
  OwenSobolSampler(std::uint32_t spp, std::uint64_t seed) : spp_(spp), seed_(seed) {}
  Point2 sample(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t index) const override {
    const std::uint64_t h = pixel_hash(px, py, dim, seed_);
    const ScrambledPoint2 p = owen_sobol_point(permute_index(index, spp_, sampler_key(h, kIndexStream)), h);
    return {p.x, p.y};
  }

 private:
  std::uint32_t spp_;
  std::uint64_t seed_;
};

// pmj02 builds a sequence level by level, so a pixel's points come at once.
class Pmj02Sampler final : public RenderSampler {
 public:
  Pmj02Sampler(std::uint32_t spp, std::uint64_t seed) : spp_(spp), seed_(seed) {}
  Point2 sample(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t index) const override {
    const std::uint64_t h = pixel_hash(px, py, dim, seed_);
    return pmj02_points(spp_, h)[permute_index(index, spp_, sampler_key(h, kIndexStream))];
  }
  void pixel_samples(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t spp,
                     Point2* out) const override {
    const std::uint64_t h = pixel_hash(px, py, dim, seed_);
    const PointList points = pmj02_points(spp_, h);
    const std::uint64_t key = sampler_key(h, kIndexStream);
    for (std::uint32_t i = 0; i < spp; ++i) out[i] = points[permute_index(i, spp_, key)];
  }

 private:
  std::uint32_t spp_;
  std::uint64_t seed_;
};

class ShiftSetsSampler final : public RenderSampler {
 public:
  ShiftSetsSampler(std::shared_ptr<const SetsBySpp> all, std::uint32_t spp, std::uint64_t seed)
      : all_(std::move(all)), sets_(all_->at(spp)), spp_(spp), seed_(seed) {}
  Point2 sample(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t index) const override {
    const std::uint64_t h = pixel_hash(px, py, dim, seed_);
    const PointList& set = sets_[sampler_key(h, kSetStream) % sets_.size()];
    const Point2 p = set[permute_index(index, spp_, sampler_key(h, kIndexStream))];
    double u = 0, v = 0;
    fpo_pixel_offset(px, py, dim, seed_, &u, &v);
    return {wrap01(p.x + u), wrap01(p.y + v)};
  }

 private:
  std::shared_ptr<const SetsBySpp> all_;  // keeps sets_ alive
  const std::vector<PointList>& sets_;
  std::uint32_t spp_;
  std::uint64_t seed_;
};

// An n-rooks set moved by whole strata and re-jittered inside each point's
// own 1/n x 1/n cell: x' = ((c + a) mod n + u) / n, c = floor(x n).
class StrataSampler final : public RenderSampler {
 public:
  StrataSampler(std::shared_ptr<const SetsBySpp> all, std::uint32_t spp, std::uint64_t seed)
      : all_(std::move(all)), sets_(all_->at(spp)), spp_(spp), seed_(seed) {}
  Point2 sample(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t index) const override {
    const std::uint64_t h = pixel_hash(px, py, dim, seed_);
    const PointList& set = sets_[sampler_key(h, kSetStream) % sets_.size()];
    const std::uint32_t j = permute_index(index, spp_, sampler_key(h, kIndexStream));
    const std::uint64_t strata = sampler_key(h, kStrataStream);
    const std::uint64_t a = (strata & 0xffffffffu) % spp_, b = (strata >> 32) % spp_;
    const double n = spp_;
    const auto cell = [&](double t) { return std::min<std::uint64_t>(static_cast<std::uint64_t>(t * n), spp_ - 1); };
    const std::uint64_t jitter = sampler_key(h, kJitterStream);
    return {wrap01(static_cast<double>((cell(set[j].x) + a) % spp_) / n + hashed_unit(jitter, j, 0) / n),
            wrap01(static_cast<double>((cell(set[j].y) + b) % spp_) / n + hashed_unit(jitter, j, 1) / n)};
  }

 private:
  std::shared_ptr<const SetsBySpp> all_;  // keeps sets_ alive
  const std::vector<PointList>& sets_;
  std::uint32_t spp_;
  std::uint64_t seed_;
};

// A multi-jittered set (n = m^2) with its coarse and fine stratum indices
// shifted separately per axis, x' = (((cx/m + a) mod m) m + (cx mod m + b)
// mod m + u) / n, a, b (and the y axis' own) from key(h, 6) and key(h, 7), u
// a fresh jitter: for a fixed point every (coarse, fine, offset) is uniform,
// so every sample is uniform, and each variant is multi-jittered again.
class MultiJitterSampler final : public RenderSampler {
 public:
  MultiJitterSampler(std::vector<MultiJitteredCells> sets, std::uint32_t spp, std::uint64_t seed)
      : sets_(std::move(sets)), spp_(spp), seed_(seed) {}
  Point2 sample(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t index) const override {
    const std::uint64_t h = pixel_hash(px, py, dim, seed_);
    const MultiJitteredCells& set = sets_[sampler_key(h, kSetStream) % sets_.size()];
    const std::uint32_t j = permute_index(index, spp_, sampler_key(h, kIndexStream));
    const std::uint64_t coarse = sampler_key(h, kColumnStream), fine = sampler_key(h, kRowStream);
    const std::uint32_t m = set.m;
    const auto shift = [m](std::uint32_t c, std::uint64_t a, std::uint64_t b) {
      return static_cast<std::uint32_t>((c / m + a % m) % m * m + (c % m + b % m) % m);
    };
    const std::uint64_t jitter = sampler_key(h, kJitterStream);
    const double n = spp_;
    return {wrap01((shift(set.cx[j], coarse & 0xffffffffu, fine & 0xffffffffu) + hashed_unit(jitter, j, 0)) / n),
            wrap01((shift(set.cy[j], coarse >> 32, fine >> 32) + hashed_unit(jitter, j, 1)) / n)};
  }

 private:
  std::vector<MultiJitteredCells> sets_;
  std::uint32_t spp_;
  std::uint64_t seed_;
};

// A nested uniform (Owen) scramble of the `bits`-bit index c: bit l (from the
// top) flipped by a hash of the key, l and the bits above it. A bijection
// that maps every dyadic interval onto one of the same length.
std::uint32_t owen_scramble_index(std::uint32_t c, int bits, std::uint64_t key) {
  std::uint32_t out = c;
  for (int level = 0; level < bits; ++level) {
    const std::uint32_t above = c >> (bits - level);
    const std::uint64_t flip = splitmix_finalize(key ^ (std::uint64_t{above} << 6 | static_cast<std::uint64_t>(level)));
    out ^= static_cast<std::uint32_t>(flip & 1u) << (bits - 1 - level);
  }
  return out;
}

// A base-2 (0,k,2)-net (n = 2^k) served with its 1/n column and row indices
// Owen-scrambled per axis (keys key(h, 6), key(h, 7)) and a fresh jitter
// inside the 1/n x 1/n cell: every elementary interval is mapped onto one, so
// each pixel's set is a net again, and every sample is uniform.
// With `xor_shift` the indices get a random digital shift instead (c XOR a,
// a uniform in [0, n) per axis): also a bijection of every level's dyadic
// intervals, and one that moves whole blocks rigidly. With `wrap_offsets`
// the offset inside the cell is the point's own, shifted by one uniform w per
// (pixel, dimension, axis) and wrapped inside the cell (frac(frac(t n) + w)),
// as the library's stratum-keeping shift treats offsets.
class OwenNetSampler final : public RenderSampler {
 public:
  OwenNetSampler(std::shared_ptr<const SetsBySpp> all, std::uint32_t spp, std::uint64_t seed, bool xor_shift,
                 bool wrap_offsets)
      : all_(std::move(all)),
        sets_(all_->at(spp)),
        spp_(spp),
        bits_(0),
        seed_(seed),
        xor_shift_(xor_shift),
        wrap_offsets_(wrap_offsets) {
    while ((1u << bits_) < spp) ++bits_;
  }
  Point2 sample(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t index) const override {
    const std::uint64_t h = pixel_hash(px, py, dim, seed_);
    const PointList& set = sets_[sampler_key(h, kSetStream) % sets_.size()];
    const std::uint32_t j = permute_index(index, spp_, sampler_key(h, kIndexStream));
    const double n = spp_;
    const auto cell = [&](double t) { return std::min<std::uint32_t>(static_cast<std::uint32_t>(t * n), spp_ - 1); };
    const std::uint64_t jitter = sampler_key(h, kJitterStream);
    const auto offset = [&](double t, std::uint32_t axis) {
      if (!wrap_offsets_) return hashed_unit(jitter, j, axis);
      const double own = t * n - std::floor(t * n), shifted = own + hashed_unit(jitter, 0, 2 + axis);
      return std::min(shifted < 1 ? shifted : shifted - 1, kOneMinusEpsilon);
    };
    return {wrap01((scramble(cell(set[j].x), sampler_key(h, kColumnStream)) + offset(set[j].x, 0)) / n),
            wrap01((scramble(cell(set[j].y), sampler_key(h, kRowStream)) + offset(set[j].y, 1)) / n)};
  }

 private:
  std::shared_ptr<const SetsBySpp> all_;  // keeps sets_ alive
  const std::vector<PointList>& sets_;
  std::uint32_t spp_;
  std::uint32_t scramble(std::uint32_t c, std::uint64_t key) const {
    return xor_shift_ ? c ^ static_cast<std::uint32_t>(key & (spp_ - 1)) : owen_scramble_index(c, bits_, key);
  }
  int bits_;
  std::uint64_t seed_;
  bool xor_shift_, wrap_offsets_;
};

// n = 2^k and every elementary interval of area 1/n (2^a x 2^(k-a) cells)
// holds exactly one point.
bool is_base2_net(const PointList& set) {
  const auto n = static_cast<std::uint32_t>(set.size());
  int k = 0;
  while ((1u << k) < n) ++k;
  if ((1u << k) != n) return false;
  for (int a = 0; a <= k; ++a) {
    std::vector<char> seen(n, 0);
    for (const Point2& p : set) {
      const auto i = std::min<std::uint32_t>(static_cast<std::uint32_t>(p.x * (1u << a)), (1u << a) - 1);
      const auto j = std::min<std::uint32_t>(static_cast<std::uint32_t>(p.y * (1u << (k - a))), (1u << (k - a)) - 1);
      if (seen[(i << (k - a)) | j]++) return false;
    }
  }
  return true;
}

// Every column and every row of width 1/n holds exactly one point.
bool is_n_rooks(const PointList& set) {
  const std::size_t n = set.size();
  std::vector<char> column(n, 0), row(n, 0);
  for (const Point2& p : set) {
    const auto c = std::min<std::size_t>(static_cast<std::size_t>(p.x * static_cast<double>(n)), n - 1);
    const auto r = std::min<std::size_t>(static_cast<std::size_t>(p.y * static_cast<double>(n)), n - 1);
    if (column[c]++ || row[r]++) return false;
  }
  return true;
}

class SymmetricSampler final : public RenderSampler {
 public:
  SymmetricSampler(std::unique_ptr<RenderSampler> inner, std::uint64_t seed) : inner_(std::move(inner)), seed_(seed) {}
  Point2 sample(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t index) const override {
    return apply(symmetry(px, py, dim), inner_->sample(px, py, dim, index));
  }
  void pixel_samples(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t spp,
                     Point2* out) const override {
    inner_->pixel_samples(px, py, dim, spp, out);
    const std::uint64_t g = symmetry(px, py, dim);
    for (std::uint32_t i = 0; i < spp; ++i) out[i] = apply(g, out[i]);
  }

 private:
  std::uint64_t symmetry(std::uint32_t px, std::uint32_t py, std::uint32_t dim) const {
    return sampler_key(pixel_hash(px, py, dim, seed_), kSymmetryStream) % 8;
  }
  static Point2 apply(std::uint64_t g, Point2 p) {
    if (g & 1) std::swap(p.x, p.y);
    if (g & 2) p.x = wrap01(-p.x);
    if (g & 4) p.y = wrap01(-p.y);
    return p;
  }
  std::unique_ptr<RenderSampler> inner_;
  std::uint64_t seed_;
};

// 1 - |2t - 1| on [0,1), kept below 1.
double tent(double t) { return t < 0.5 ? 2 * t : std::min(2 - 2 * t, kOneMinusEpsilon); }

class BakerSampler final : public RenderSampler {
 public:
  explicit BakerSampler(std::unique_ptr<RenderSampler> inner) : inner_(std::move(inner)) {}
  Point2 sample(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t index) const override {
    const Point2 p = inner_->sample(px, py, dim, index);
    return {tent(p.x), tent(p.y)};
  }
  void pixel_samples(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t spp,
                     Point2* out) const override {
    inner_->pixel_samples(px, py, dim, spp, out);
    for (std::uint32_t i = 0; i < spp; ++i) out[i] = {tent(out[i].x), tent(out[i].y)};
  }

 private:
  std::unique_ptr<RenderSampler> inner_;
};

}  // namespace

std::uint64_t sampler_key(std::uint64_t h, std::uint64_t stream) {
  return splitmix_finalize(h ^ (stream * 0x9e3779b97f4a7c15ull));
}

SamplerSpec random_sampler() {
  return {"random", [](std::uint32_t, std::uint64_t seed) -> std::unique_ptr<RenderSampler> {
            return std::make_unique<RandomSampler>(seed);
          }};
}

SamplerSpec jittered_sampler() {
  return {"jittered", [](std::uint32_t spp, std::uint64_t seed) -> std::unique_ptr<RenderSampler> {
            return std::make_unique<JitteredSampler>(spp, seed);
          }};
}

SamplerSpec owen_sobol_sampler() {
  return {"owen-sobol", [](std::uint32_t spp, std::uint64_t seed) -> std::unique_ptr<RenderSampler> {
            return std::make_unique<OwenSobolSampler>(spp, seed);
          }};
}

SamplerSpec pmj02_sampler() {
  return {"pmj02", [](std::uint32_t spp, std::uint64_t seed) -> std::unique_ptr<RenderSampler> {
            return std::make_unique<Pmj02Sampler>(spp, seed);
          }};
}

SamplerSpec latin_sampler() {
  return {"latin", [](std::uint32_t spp, std::uint64_t seed) -> std::unique_ptr<RenderSampler> {
            return std::make_unique<LatinSampler>(spp, seed);
          }};
}

SamplerSpec cmj_sampler() {
  return {"cmj", [](std::uint32_t spp, std::uint64_t seed) -> std::unique_ptr<RenderSampler> {
            return std::make_unique<CmjSampler>(spp, seed);
          }};
}

SamplerSpec mj_spaced_sampler(std::uint32_t sets_per_spp) {
  if (sets_per_spp < 1) throw std::invalid_argument("mj-spaced: at least one set");
  // Built once per spp for every image and row that shares the spec.
  auto cache = std::make_shared<std::map<std::uint32_t, std::vector<MultiJitteredCells>>>();
  return {"mj-spaced", [cache, sets_per_spp](std::uint32_t spp, std::uint64_t seed) -> std::unique_ptr<RenderSampler> {
            if (square_side(spp) < 2)
              throw std::invalid_argument("mj-spaced needs a square spp >= 4, not " + std::to_string(spp));
            std::vector<MultiJitteredCells>& sets = (*cache)[spp];
            for (std::uint32_t s = static_cast<std::uint32_t>(sets.size()); s < sets_per_spp; ++s)
              sets.push_back(multi_jittered_cells(mj_spaced_set(spp, s)));
            return std::make_unique<MultiJitterSampler>(sets, spp, seed);
          }};
}

namespace {

// Why `set` cannot be served with `randomisation`, or "" when it can.
std::string refusal(const PointList& set, SetRandomisation randomisation) {
  switch (randomisation) {
    case SetRandomisation::Shift:
      return "";
    case SetRandomisation::Strata:
      return is_n_rooks(set) ? "" : "is not n-rooks (one point per 1/n column and row)";
    case SetRandomisation::MultiJitter:
      return multi_jittered_cells(set).m ? "" : "is not multi-jittered (n-rooks and one point per sqrt(n) cell)";
    case SetRandomisation::Owen:
      return is_base2_net(set) ? "" : "is not a base-2 (0,m,2)-net";
    case SetRandomisation::DigitalShift:
    case SetRandomisation::DigitalShiftWrap:  // a bijection of the 1/n columns: keeps n-rooks, and nets
      return (set.size() & (set.size() - 1)) == 0 && is_n_rooks(set) ? "" : "is not n-rooks with n a power of two";
  }
  return "";
}

}  // namespace

SamplerSpec stored_sets_sampler(const std::string& name, std::shared_ptr<const SetsBySpp> sets,
                                SetRandomisation randomisation) {
  return {name, [name, sets, randomisation](std::uint32_t spp, std::uint64_t seed) -> std::unique_ptr<RenderSampler> {
            const auto it = sets->find(spp);
            if (it == sets->end() || it->second.empty())
              throw std::invalid_argument(name + ": no point sets of n = " + std::to_string(spp));
            for (const PointList& set : it->second) {
              if (set.size() != spp)
                throw std::invalid_argument(name + ": a set of n = " + std::to_string(spp) + " has another size");
              const std::string why = refusal(set, randomisation);
              if (!why.empty()) throw std::invalid_argument(name + ": a set of n = " + std::to_string(spp) + " " + why);
            }
            switch (randomisation) {
              case SetRandomisation::Strata:
                return std::make_unique<StrataSampler>(sets, spp, seed);
              case SetRandomisation::MultiJitter: {
                std::vector<MultiJitteredCells> cells;
                for (const PointList& set : it->second) cells.push_back(multi_jittered_cells(set));
                return std::make_unique<MultiJitterSampler>(std::move(cells), spp, seed);
              }
              case SetRandomisation::Owen:
              case SetRandomisation::DigitalShift:
              case SetRandomisation::DigitalShiftWrap:
                return std::make_unique<OwenNetSampler>(sets, spp, seed, randomisation != SetRandomisation::Owen,
                                                        randomisation == SetRandomisation::DigitalShiftWrap);
              case SetRandomisation::Shift:
                break;
            }
            return std::make_unique<ShiftSetsSampler>(sets, spp, seed);
          }};
}

}  // namespace fpo::gen::analysis

namespace fpo::gen::analysis {

SamplerSpec with_symmetries(const SamplerSpec& inner) {
  const SamplerFactory make = inner.make;
  return {inner.name + "+d4", [make](std::uint32_t spp, std::uint64_t seed) -> std::unique_ptr<RenderSampler> {
            return std::make_unique<SymmetricSampler>(make(spp, seed), seed);
          }};
}

SamplerSpec with_baker(const SamplerSpec& inner) {
  const SamplerFactory make = inner.make;
  return {inner.name + "+baker", [make](std::uint32_t spp, std::uint64_t seed) -> std::unique_ptr<RenderSampler> {
            return std::make_unique<BakerSampler>(make(spp, seed));
          }};
}

}  // namespace fpo::gen::analysis
