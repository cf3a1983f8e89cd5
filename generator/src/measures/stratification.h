// SPDX-License-Identifier: GPL-3.0-or-later
// Exact stratification checks of a point set in [0,1)^2: n-rooks (one point
// in each of the n columns [j/n, (j+1)/n), or rows) and the (0,m,2)-net
// property in base 2 (n = 2^m; one point in every elementary interval
// [a 2^-k, (a+1) 2^-k) x [b 2^-(m-k), (b+1) 2^-(m-k)), k = 0..m).
//
// Exact: the stratum of x is computed without rounding error (an fma gives
// the sign of x*n - j exactly), so a point on a boundary counts where the
// half-open intervals put it.
#pragma once

#include <cstddef>
#include <cstdint>

#include "torus/point.h"

namespace fpo::gen::analysis {

// floor(x * n) exactly, for x in [0,1) and 1 <= n <= 2^52.
std::size_t exact_stratum(double x, std::size_t n);

// Every one of the n columns (x) or rows (y) holds exactly one point.
bool is_stratified_x(const PointList& points);
bool is_stratified_y(const PointList& points);

// n is a power of two and the set is a (0,m,2)-net in base 2.
bool is_dyadic_net(const PointList& points);

// The first shape k (x split in 2^k) whose intervals do not hold one point
// each, or -1 when the set is a net (or n is not a power of two: -2).
int first_failing_net_shape(const PointList& points);

}  // namespace fpo::gen::analysis
