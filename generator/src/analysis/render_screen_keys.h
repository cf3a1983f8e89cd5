// SPDX-License-Identifier: GPL-3.0-or-later
// Screen-space keys: a T x T tile of per-pixel randomisation keys, chosen
// offline so that neighbouring pixels' errors cancel (blue-noise error in
// screen space), after the idea of Heitz, Belcour et al. 2019 ("A
// Low-Discrepancy Sampler that Distributes Monte Carlo Errors as a Blue Noise
// in Screen Space"): optimise the keys directly on the error images of a
// family of test integrands.
//
// Pixel p of the tile has a key (set s(p), offset o(p)); its spp samples are
// the stored set s(p) of spp points shifted by o(p) + g on the torus, where g
// is one uniform shift per (dimension, seed, frame) shared by the whole image.
// So every sample is uniform (g is), the estimator is unbiased, and a pixel's
// points are a stored set under a uniform shift, as with independent pixels:
// each pixel's own error (raw MSE) is the independent sampler's.
//
// The objective, over a bank of test integrands f_k (random half-planes of
// the square, seen through a uniform shift g_k: a shift-invariant family, so
// the optimised relation between pixels holds for every g), is
//   J = sum_k || G_sigma * E_k ||^2,  E_k(p) = mean_i f_k(x_i(p)) - I(f_k),
// the error images blurred by a periodic Gaussian on the tile. Moves: a new
// random key for one pixel, or the keys of two pixels swapped; simulated
// annealing over the exact change of J (kept up to date with the images
// blurred by the Gaussian's autocorrelation).
#pragma once

#include <cstdint>
#include <vector>

#include "torus/point.h"

namespace fpo::gen::analysis {

// How a key's offset and the uniform shift g act on a point:
//   Toroidal  x + o mod 1 per coordinate
//   Xor       a digital shift: the 32 leading binary digits of each coordinate
//             XORed with o's (the digits below kept), a bijection mapping every
//             dyadic interval onto one, so (0,m,2)-nets stay nets; XOR with
//             uniform digits is uniform.
enum class ScreenKeyShift { Toroidal, Xor };

// `point` moved by `offset` (both in [0,1)^2).
Point2 apply_screen_shift(ScreenKeyShift shift, Point2 point, Point2 offset);

struct ScreenKey {
  std::uint32_t set = 0;  // which of the candidate sets
  Point2 offset;          // toroidal offset in [0,1)^2
};

struct ScreenKeysOptions {
  std::uint32_t tile = 64;         // T, the tile is T x T pixels
  double sigma = 1.0;              // the blur whose energy is minimised (pixels)
  std::uint32_t integrands = 256;  // test half-planes in the bank
  double sweeps = 100;             // proposals per pixel
  std::uint64_t seed = 0;
  ScreenKeyShift shift = ScreenKeyShift::Toroidal;
};

struct ScreenKeysResult {
  std::vector<ScreenKey> keys;                    // T * T, row-major (y * T + x)
  double objective_start = 0, objective_end = 0;  // J per integrand and pixel
};

// The bank's mean blurred error energy per pixel for `keys` (J / (K T^2)),
// over `integrands` test half-planes drawn from `seed`; for held-out checks.
double screen_keys_objective(const std::vector<PointList>& sets, const std::vector<ScreenKey>& keys,
                             const ScreenKeysOptions& options);

// Optimises the tile's keys for candidate sets of equal size (one set of one
// point {0, 0} serves spp = 1). Throws std::invalid_argument for no sets,
// sets of different sizes or a tile that is not a power of two in [4, 256].
ScreenKeysResult optimise_screen_keys(const std::vector<PointList>& sets, const ScreenKeysOptions& options);

// The area of {y in [0,1]^2 : (y - q) . n < 0}, in closed form (polygon clip).
double half_plane_square_area(Point2 q, Point2 n);

}  // namespace fpo::gen::analysis
