// SPDX-License-Identifier: GPL-3.0-or-later
// Points on the unit torus and the few operations the generator needs on them.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "torus_distance.h"

namespace fpo::gen {

struct Point2 {
  double x = 0;
  double y = 0;
  friend bool operator==(const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }
};
// Point arrays are handed to the C runtime as interleaved doubles.
static_assert(sizeof(Point2) == 2 * sizeof(double), "Point2 must be two packed doubles");

using PointList = std::vector<Point2>;

// The largest double below 1: where rounding would otherwise land on 1.0.
inline constexpr double kOneMinusEpsilon = 0x1.fffffffffffffp-1;

// Wraps any finite coordinate into [0,1). x - floor(x) can round to exactly
// 1.0 for tiny negative x, so clamp below 1 as a toroidal shift does.
inline double wrap01(double x) {
  x -= std::floor(x);
  return x < 1.0 ? x : kOneMinusEpsilon;
}

// Squared toroidal distance: the runtime's exact measure's formula.
inline double torus_distance2(const Point2& a, const Point2& b) { return fpo::detail::torus_dist2(a.x, a.y, b.x, b.y); }

inline const double* interleaved(const PointList& points) { return &points.data()->x; }

}  // namespace fpo::gen
