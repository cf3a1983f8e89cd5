// SPDX-License-Identifier: GPL-3.0-or-later
// The samplers the render benchmark compares, behind one small interface that
// follows a renderer's: a sampler is made for one spp and one seed, is
// immutable, and returns 2D sample `index` (< spp) of pixel (px, py) in
// dimension `dim`, in [0,1)^2. Dimension 0 is the pixel footprint, 1 the
// light; other dimensions are independent again.
//
// Per (pixel, dimension) every sampler draws from h = fpo_hash(px, py, dim,
// seed) (fpo.h), so pixels and dimensions are decorrelated and a seed is a
// whole independent image:
//   random     u = hashed_unit(h, index, 0), v = hashed_unit(h, index, 1)
//              (torus/random_points.h)
//   jittered   spp = m^2; stratum j = permute_index(index, spp, key(h, 2)),
//              cell (j mod m, j div m), jittered by the random sampler's u, v
//   owen-sobol the 2D Owen-scrambled Sobol points of owen_sobol.h (Burley
//              2020), padded per dimension like pbrt-v4's PaddedSobol: point
//              owen_sobol_point(permute_index(index, spp, key(h, 2)), h), so
//              each (pixel, dimension) has its own scramble seed and its own
//              index permutation
//   pmj02      the pmj02 sequence of pmj02.h with seed h, its first spp
//              points, point permute_index(index, spp, key(h, 2))
//   latin      random n-rooks (Latin hypercube): column c =
//              permute_index(index, spp, key(h, 2)), row
//              permute_index(c, spp, key(h, 7)), jittered by
//              hashed_unit(key(h, 5), c, 0 / 1)
//   cmj        correlated multi-jittered (Kensler 2013), see CmjSampler
//   mj-spaced  multi-jittered sets spaced apart (baselines/multi_jittered.h),
//              served with the +mj randomisation below
//   set:M      stored sets of n = spp (the analysis' own randomisation, not
//              the library sampler's, which has its own rows): set number
//              key(h, 1) mod sets, point permute_index(index, spp, key(h, 2)),
//              shifted by fpo_pixel_offset(px, py, dim, seed) with wrap-around
// where key(h, c) = splitmix_finalize(h ^ (c * 0x9e3779b97f4a7c15)). The
// shift makes every sample uniform in [0,1)^2 (so estimates are unbiased),
// and the index permutation pairs dimension 0's samples with dimension 1's
// independently.
//
// Two randomisations on top of any sampler, both keeping every sample
// uniform (so estimates stay unbiased):
//   +d4     the square's symmetry number key(h, 3) mod 8 applied to each
//           sample on the torus: bit 0 swaps x and y, bit 1 maps x -> -x,
//           bit 2 y -> -y (mod 1). An isometry: every distance is kept.
//           After a uniform shift u, g(x + u) = g(x) + g(u) is the symmetric
//           set under another uniform shift.
//   +baker  the baker's (tent) transform t -> 1 - |2t - 1| of each
//           coordinate (Hickernell 2002, for shifted lattice rules): the
//           tent maps a uniform coordinate to a uniform one and makes the
//           integrand seen on the torus, f(tent(x), tent(y)), continuous
//           across the wrap-around, which a toroidal shift otherwise turns
//           into a discontinuity. It folds the four quadrants of the
//           shifted set onto each other, so spacing survives only within
//           each quadrant's quarter of the points.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "torus/point.h"

namespace fpo::gen::analysis {

class RenderSampler {
 public:
  virtual ~RenderSampler() = default;
  virtual Point2 sample(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t index) const = 0;
  // Samples 0 .. spp-1 of (px, py, dim) into out: the same points as
  // sample(), for samplers that build a whole pixel's pattern at once.
  virtual void pixel_samples(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t spp,
                             Point2* out) const {
    for (std::uint32_t i = 0; i < spp; ++i) out[i] = sample(px, py, dim, i);
  }
};

// Makes the sampler of (spp, seed); throws std::invalid_argument for an spp it
// cannot serve.
using SamplerFactory = std::function<std::unique_ptr<RenderSampler>(std::uint32_t spp, std::uint64_t seed)>;

struct SamplerSpec {
  std::string name;  // the benchmark's row name, e.g. "jittered"
  SamplerFactory make;
};

std::uint64_t sampler_key(std::uint64_t h, std::uint64_t stream);

SamplerSpec random_sampler();
SamplerSpec jittered_sampler();  // spp must be a square
SamplerSpec owen_sobol_sampler();
SamplerSpec pmj02_sampler();
SamplerSpec latin_sampler();
SamplerSpec cmj_sampler();  // any spp: m x (spp / m) cells, m the largest divisor <= sqrt(spp)
// Square spp >= 4; `sets_per_spp` sets (seeds 0 ..), built on first use.
SamplerSpec mj_spaced_sampler(std::uint32_t sets_per_spp = 8);

// Sets of one n each, keyed by n = spp; a spp without sets is refused.
using SetsBySpp = std::map<std::uint32_t, std::vector<PointList>>;
// How a stored set is randomised per (pixel, dimension):
//   Shift   the toroidal shift fpo_pixel_offset(px, py, dim, seed) (above)
//   Strata  for n-rooks sets only (one point in every 1/n column and row):
//           point (x, y) in cell (c, r) = (floor(x n), floor(y n)) goes to
//           (((c + a) mod n + u) / n, ((r + b) mod n + v) / n), a and b the
//           low and high 32 bits of key(h, 4) mod n, (u, v) =
//           hashed_unit(key(h, 5), j, 0 / 1) for stored point j: whole-stratum
//           shifts and a fresh uniform offset inside the point's own cell
//           (the stratum-keeping randomisation of docs/stratified.md). Every
//           sample stays uniform and both projections stay stratified with
//           independent jitter, as Owen-Sobol's are; points move by less
//           than sqrt(2)/n, against a spacing of about 1/sqrt(n).
//   MultiJitter  for multi-jittered sets (n = m^2, n-rooks, one point per
//           m x m cell): per axis the coarse index c div m and the fine
//           index c mod m shifted separately mod m (keys key(h, 6), key(h, 7)),
//           a fresh offset inside the 1/n cell; every variant is multi-
//           jittered and every sample uniform.
//   Owen    for base-2 (0,k,2)-nets (n = 2^k): the 1/n column and row
//           indices Owen-scrambled (nested uniform scrambling of their k
//           bits, keys key(h, 6), key(h, 7)), a fresh offset inside the cell:
//           a net again, every sample uniform.
//   DigitalShift  for n-rooks sets with n a power of two (nets among
//           them): the 1/n column and row indices XORed with a uniform
//           a in [0, n) per axis (a random digital shift), a fresh offset.
//           A bijection of the columns (n-rooks kept) that maps every
//           dyadic interval onto one (nets kept); every sample uniform.
//   DigitalShiftWrap  the same XOR, but the offset inside the 1/n cell is
//           the point's own shifted by one uniform w per (pixel, dimension,
//           axis) and wrapped inside the cell, as the library's
//           stratum-keeping shift does.
enum class SetRandomisation { Shift, Strata, MultiJitter, Owen, DigitalShift, DigitalShiftWrap };
SamplerSpec stored_sets_sampler(const std::string& name, std::shared_ptr<const SetsBySpp> sets,
                                SetRandomisation randomisation = SetRandomisation::Shift);

SamplerSpec with_symmetries(const SamplerSpec& inner);  // name + "+d4"
SamplerSpec with_baker(const SamplerSpec& inner);       // name + "+baker"

}  // namespace fpo::gen::analysis
