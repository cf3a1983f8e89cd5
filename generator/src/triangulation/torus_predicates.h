// SPDX-License-Identifier: GPL-3.0-or-later
// Exact orientation and incircle tests on the unit torus: points in [0,1)^2
// translated by integer offsets. A static filter (inline, below) decides
// almost every call; the rest go to CGAL's exact kernel predicates
// (torus_predicates.cpp, the flat triangulation's only CGAL user; no CGAL
// header is reachable from here).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "torus/point.h"

namespace fpo::gen {

// An integer translation of a point on the unit torus (a periodic copy).
struct TorusOffset {
  std::int8_t x = 0;
  std::int8_t y = 0;
  friend TorusOffset operator+(TorusOffset a, TorusOffset b) {
    return {static_cast<std::int8_t>(a.x + b.x), static_cast<std::int8_t>(a.y + b.y)};
  }
  friend TorusOffset operator-(TorusOffset a, TorusOffset b) {
    return {static_cast<std::int8_t>(a.x - b.x), static_cast<std::int8_t>(a.y - b.y)};
  }
  friend bool operator==(TorusOffset a, TorusOffset b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(TorusOffset a, TorusOffset b) { return !(a == b); }
};

// The exact predicates (CGAL), for what the filter leaves open.
int torus_orientation_exact(const Point2& p, const Point2& q, const Point2& r, TorusOffset op, TorusOffset oq,
                            TorusOffset orr);
int torus_side_of_circle_exact(const Point2& p, const Point2& q, const Point2& r, const Point2& s, TorusOffset op,
                               TorusOffset oq, TorusOffset orr, TorusOffset os);

// ---- The static filter ----
// Each predicate first evaluates its determinant in doubles on coordinates
// relative to the last point, with a bound on the absolute error, and decides
// when the determinant's magnitude exceeds the bound; otherwise CGAL's exact
// predicate decides (ties included). So the answer is always the exact sign.
//
// A relative coordinate is t + k: t = fl(a - b) (a, b in [0,1)) and k the
// integer offset difference, so d = fl(t + k) is off the exact a - b + k by at
// most u |t| + u |d| <= u (1 + m), u = 2^-53 and m the largest |d| of the
// call (both roundings are to nearest). A product of j such coordinates is
// then off by at most j E (m + E)^(j-1), E = u (1 + m); the evaluation's own
// rounding is bounded as in Shewchuk's orient2d / incircle (errboundA times
// the permanent, or a bound of it). The bound is computed with a safety factor for its own
// rounding; tiny coordinates (underflow) go to the exact predicate.

namespace torus_filter {

inline constexpr double kUnit = 0x1p-53;
inline constexpr double kOrientErrA = (3 + 16 * kUnit) * kUnit;
inline constexpr double kIncircleErrA = (10 + 96 * kUnit) * kUnit;
inline constexpr double kBoundSafety = 1 + 1e-10;
inline constexpr double kTinyCoordinate = 1e-60;

// Adding k = 0 changes no bit of a nonzero t (only the sign of a zero, which
// no decision reads: the filter decides only when |det| exceeds a positive
// bound), so no branch.
inline double relative(double a, double b, int k) { return (a - b) + static_cast<double>(k); }

// +1 / -1 when the filter decides, 0 when the exact predicate must.
inline int orientation(const Point2& p, const Point2& q, const Point2& r, TorusOffset op, TorusOffset oq,
                       TorusOffset orr) {
  const double ax = relative(p.x, r.x, op.x - orr.x), ay = relative(p.y, r.y, op.y - orr.y);
  const double bx = relative(q.x, r.x, oq.x - orr.x), by = relative(q.y, r.y, oq.y - orr.y);
  const double left = ax * by, right = ay * bx;
  const double det = left - right;
  const double m = std::max(std::max(std::fabs(ax), std::fabs(ay)), std::max(std::fabs(bx), std::fabs(by)));
  if (m < kTinyCoordinate) return 0;
  const double e = kUnit * (1 + m);
  const double bound = (kOrientErrA * (std::fabs(left) + std::fabs(right)) + 4 * e * (m + e)) * kBoundSafety;
  if (det > bound) return 1;
  if (det < -bound) return -1;
  return 0;
}

inline int side_of_circle(const Point2& p, const Point2& q, const Point2& r, const Point2& s, TorusOffset op,
                          TorusOffset oq, TorusOffset orr, TorusOffset os) {
  const double adx = relative(p.x, s.x, op.x - os.x), ady = relative(p.y, s.y, op.y - os.y);
  const double bdx = relative(q.x, s.x, oq.x - os.x), bdy = relative(q.y, s.y, oq.y - os.y);
  const double cdx = relative(r.x, s.x, orr.x - os.x), cdy = relative(r.y, s.y, orr.y - os.y);
  const double bc_l = bdx * cdy, bc_r = cdx * bdy;
  const double ca_l = cdx * ady, ca_r = adx * cdy;
  const double ab_l = adx * bdy, ab_r = bdx * ady;
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  const double det = alift * (bc_l - bc_r) + blift * (ca_l - ca_r) + clift * (ab_l - ab_r);
  const double m =
      std::max({std::fabs(adx), std::fabs(ady), std::fabs(bdx), std::fabs(bdy), std::fabs(cdx), std::fabs(cdy)});
  if (m < kTinyCoordinate) return 0;
  const double e = kUnit * (1 + m);
  const double me = m + e;
  // The permanent (|bc_l| + |bc_r|) alift + ... is at most 12 m^4 (each
  // product at most m^2, each lift at most 2 m^2): a bound from m alone, no
  // larger where it matters (the second term, 12 monomials of degree 4 with
  // inexact coordinates, is ~1/m times the first).
  const double m2 = m * m;
  const double bound = (kIncircleErrA * 12 * m2 * m2 + 48 * e * me * me * me) * kBoundSafety;
  if (det > bound) return 1;
  if (det < -bound) return -1;
  return 0;
}

// One triangle's circle against many points (the ear clipping's test):
// side_of_circle's filter with the triangle's first corner as the origin,
// (b, c, s) in the roles of (p, q, r), so the triangle's half is computed
// once. The determinant is the same polynomial in coordinates of the same
// kind, so the same bound holds; its sign is the opposite of
// side_of_circle(a, b, c, s) (moving a from the first row of the 4x4
// determinant to the last is a cyclic shift of four rows: odd).
class CircleAgainstPoints {
 public:
  CircleAgainstPoints(const Point2& a, const Point2& b, const Point2& c, TorusOffset oa, TorusOffset ob, TorusOffset oc)
      : ax_(a.x),
        ay_(a.y),
        oax_(oa.x),
        oay_(oa.y),
        bx_(relative(b.x, a.x, ob.x - oa.x)),
        by_(relative(b.y, a.y, ob.y - oa.y)),
        cx_(relative(c.x, a.x, oc.x - oa.x)),
        cy_(relative(c.y, a.y, oc.y - oa.y)),
        blift_(bx_ * bx_ + by_ * by_),
        clift_(cx_ * cx_ + cy_ * cy_),
        bc_(bx_ * cy_ - cx_ * by_),
        m_(std::max(std::max(std::fabs(bx_), std::fabs(by_)), std::max(std::fabs(cx_), std::fabs(cy_)))) {}

  // +1 / -1 as side_of_circle(a, b, c, s) when the filter decides, 0 when
  // the exact predicate must.
  int side(const Point2& s, TorusOffset os) const {
    const double sx = relative(s.x, ax_, os.x - oax_), sy = relative(s.y, ay_, os.y - oay_);
    const double slift = sx * sx + sy * sy;
    const double det = blift_ * (cx_ * sy - sx * cy_) + clift_ * (sx * by_ - bx_ * sy) + slift * bc_;
    const double m = std::max(m_, std::max(std::fabs(sx), std::fabs(sy)));
    if (m < kTinyCoordinate) return 0;
    const double e = kUnit * (1 + m);
    const double me = m + e;
    const double m2 = m * m;
    const double bound = (kIncircleErrA * 12 * m2 * m2 + 48 * e * me * me * me) * kBoundSafety;
    if (det > bound) return -1;
    if (det < -bound) return 1;
    return 0;
  }

 private:
  double ax_, ay_;
  int oax_, oay_;
  double bx_, by_, cx_, cy_, blift_, clift_, bc_, m_;
};

}  // namespace torus_filter

// Sign of the orientation of (p+op, q+oq, r+or), exactly (the translations
// are exact too): +1 counterclockwise, -1 clockwise, 0 collinear.
inline int torus_orientation(const Point2& p, const Point2& q, const Point2& r, TorusOffset op, TorusOffset oq,
                             TorusOffset orr) {
  if (const int sign = torus_filter::orientation(p, q, r, op, oq, orr)) return sign;
  return torus_orientation_exact(p, q, r, op, oq, orr);
}

// Where s+os lies relative to the circle through the counterclockwise triangle
// (p+op, q+oq, r+or), exactly: +1 inside, 0 on it, -1 outside.
inline int torus_side_of_circle(const Point2& p, const Point2& q, const Point2& r, const Point2& s, TorusOffset op,
                                TorusOffset oq, TorusOffset orr, TorusOffset os) {
  if (const int sign = torus_filter::side_of_circle(p, q, r, s, op, oq, orr, os)) return sign;
  return torus_side_of_circle_exact(p, q, r, s, op, oq, orr, os);
}

// torus_side_of_circle(a, b, c, s, ...) for one counterclockwise triangle
// (a, b, c) and many points s, exactly.
// The corners are referenced, not copied: they must outlive the test.
class TorusCircleTest {
 public:
  TorusCircleTest(const Point2& a, const Point2& b, const Point2& c, const TorusOffset& oa, const TorusOffset& ob,
                  const TorusOffset& oc)
      : filter_(a, b, c, oa, ob, oc), a_(a), b_(b), c_(c), oa_(oa), ob_(ob), oc_(oc) {}
  int side(const Point2& s, TorusOffset os) const {
    if (const int sign = filter_.side(s, os)) return sign;
    return torus_side_of_circle_exact(a_, b_, c_, s, oa_, ob_, oc_, os);
  }

 private:
  torus_filter::CircleAgainstPoints filter_;
  const Point2 &a_, &b_, &c_;
  const TorusOffset &oa_, &ob_, &oc_;
};

}  // namespace fpo::gen
