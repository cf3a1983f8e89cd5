// SPDX-License-Identifier: GPL-3.0-or-later
// Stratified baseline point sets for the stratified-FPO comparison (docs/stratified.md):
// Owen-scrambled Sobol nets as point lists (the per-point function is in
// owen_sobol.h; pmj02 is in pmj02.h) and the best rank-1 lattice.
#pragma once

#include <cstddef>
#include <cstdint>

#include "torus/point.h"

namespace fpo::gen::analysis {

// Points 0..n-1 of owen_sobol_point(i, seed). n <= 2^32. A (0,m,2)-net when
// n = 2^m; n-rooks in x and y when n is a power of two.
PointList owen_sobol_points(std::size_t n, std::uint64_t seed);

// The generator g in [1, n) of the rank-1 lattice {(i/n, {i g / n})} with
// the largest toroidal mindist (the smallest such g on ties); gcd(g, n) = 1,
// so the lattice is n-rooks. O(n^2). n >= 2.
std::uint32_t best_rank1_generator(std::uint32_t n);

// The best rank-1 lattice of n, shifted inside the strata by a per-seed
// offset: point i = ((i + u) / n, ((i g mod n) + v) / n), u, v in [0,1)
// hashed from the seed. Exactly n-rooks; every seed has the same mindist.
PointList rank1_lattice_points(std::uint32_t n, std::uint64_t seed);

}  // namespace fpo::gen::analysis
