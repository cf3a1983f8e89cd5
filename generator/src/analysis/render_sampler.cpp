// SPDX-License-Identifier: GPL-3.0-or-later
#include "analysis/render_sampler.h"

#include <fpo/fpo.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "analysis/baselines/owen_sobol.h"
#include "analysis/baselines/pmj02.h"
#include "analysis/index_permutation.h"
#include "torus/random_points.h"

namespace fpo::gen::analysis {
namespace {

enum : std::uint64_t { kSetStream = 1, kIndexStream = 2, kSymmetryStream = 3, kStrataStream = 4, kJitterStream = 5 };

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

class FpoSetsSampler final : public RenderSampler {
 public:
  FpoSetsSampler(std::shared_ptr<const SetsBySpp> all, std::uint32_t spp, std::uint64_t seed)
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

SamplerSpec fpo_sets_sampler(const std::string& name, std::shared_ptr<const SetsBySpp> sets,
                             SetRandomisation randomisation) {
  return {name, [name, sets, randomisation](std::uint32_t spp, std::uint64_t seed) -> std::unique_ptr<RenderSampler> {
            const auto it = sets->find(spp);
            if (it == sets->end() || it->second.empty())
              throw std::invalid_argument(name + ": no point sets of n = " + std::to_string(spp));
            for (const PointList& set : it->second) {
              if (set.size() != spp)
                throw std::invalid_argument(name + ": a set of n = " + std::to_string(spp) + " has another size");
              if (randomisation == SetRandomisation::Strata && !is_n_rooks(set))
                throw std::invalid_argument(name + ": a set of n = " + std::to_string(spp) +
                                            " is not n-rooks (one point per 1/n column and row)");
            }
            if (randomisation == SetRandomisation::Strata) return std::make_unique<StrataSampler>(sets, spp, seed);
            return std::make_unique<FpoSetsSampler>(sets, spp, seed);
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
