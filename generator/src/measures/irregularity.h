// SPDX-License-Identifier: GPL-3.0-or-later
// How regular (lattice-like) a point set on the unit torus is, since a
// lattice wins on mindist alone (docs/stratified.md; definitions in
// data-schema/README.md, "Stratification").
#pragma once

#include <cstddef>

#include "torus/point.h"

namespace fpo::gen::analysis {

struct HexaticOrder {
  // psi6_j = (1/6) sum over j's 6 nearest neighbours k of exp(6 i theta_jk),
  // theta_jk the direction from j to k (toroidal, shortest image).
  double global = 0;  // |mean_j psi6_j|: 1 for a hexagonal lattice, ~1/sqrt(n) for random points
  double local = 0;   // mean_j |psi6_j|: 1 for a hexagonal lattice, ~0.36 for random points
};

// n >= 7 (six neighbours each), else std::invalid_argument. Neighbour ties
// are broken by index.
HexaticOrder hexatic_order(const PointList& points);

// The spectrum's largest peak over its ring average: the periodogram P(k) of
// the set on the frequencies of size S (spectrum.h), and the maximum over
// k != 0 in the complete rings 1 .. S/2 - 1 of P(k) / RAPS(round |k|). A
// lattice has P = n on its dual lattice (a peak of order the ring's
// frequency count); blue noise stays near ln(count).
double spectrum_peak_ratio(const PointList& points, int size);

// The spectrum size used for the stored peak: the even S with S/2 >= 2 sqrt(n)
// (frequencies to twice the mean spacing), between 16 and 256.
int spectrum_peak_size(std::size_t n);

}  // namespace fpo::gen::analysis
