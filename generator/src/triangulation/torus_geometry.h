// SPDX-License-Identifier: GPL-3.0-or-later
// Circles and distances of torus triangles, computed in one canonical way so
// that every triangulation (CGAL's and the flat one) gets bit-identical
// numbers for the same triangle: a triangle's circle and an edge's length do
// not depend on which corner a data structure stores first, nor on which
// periodic copy of the triangle it stores.
#pragma once

#include <cstdint>

#include "torus/point.h"
#include "triangulation/torus_predicates.h"

namespace fpo::gen {

// A triangle corner: the point (in [0,1)^2), its translation in the triangle's
// frame, and the point's index (which makes the corner choice canonical).
struct TorusCorner {
  Point2 p;
  int ox = 0;
  int oy = 0;
  std::uint32_t id = 0;
};

struct TorusCircle {
  Point2 center;    // near the smallest-id corner's point, not wrapped
  int frame_x = 0;  // that corner's offset: the centre in the triangle's frame
  int frame_y = 0;  // is center + frame
  double radius2 = 0;
};

// b - a along one axis with a's and b's translations: the point difference
// first (both in [0,1)), then the integer; sign-symmetric in (a, b).
inline double torus_delta(double a, double b, int oa, int ob) { return (b - a) + static_cast<double>(ob - oa); }

inline double torus_distance2(const TorusCorner& a, const TorusCorner& b) {
  const double dx = torus_delta(a.p.x, b.p.x, a.ox, b.ox);
  const double dy = torus_delta(a.p.y, b.p.y, a.oy, b.oy);
  return dx * dx + dy * dy;
}

// The circumcircle of a counterclockwise triangle, from its smallest-id corner
// and the two after it in counterclockwise order.
inline TorusCircle torus_circumcircle(const TorusCorner& k0, const TorusCorner& k1, const TorusCorner& k2) {
  const TorusCorner* k[3] = {&k0, &k1, &k2};
  int first = 0;
  if (k1.id < k[first]->id) first = 1;
  if (k2.id < k[first]->id) first = 2;
  const TorusCorner& a = *k[first];
  const TorusCorner& b = *k[(first + 1) % 3];
  const TorusCorner& c = *k[(first + 2) % 3];
  const double bx = torus_delta(a.p.x, b.p.x, a.ox, b.ox), by = torus_delta(a.p.y, b.p.y, a.oy, b.oy);
  const double cx = torus_delta(a.p.x, c.p.x, a.ox, c.ox), cy = torus_delta(a.p.y, c.p.y, a.oy, c.oy);
  const double d = 2 * (bx * cy - by * cx);
  const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  const double ux = (cy * b2 - by * c2) / d;
  const double uy = (bx * c2 - cx * b2) / d;
  return {{a.p.x + ux, a.p.y + uy}, a.ox, a.oy, ux * ux + uy * uy};
}

// CGAL's covering criterion (Periodic_2_triangulation_2): the 1-sheeted
// covering is a triangulation while every edge is at most this long, squared,
// on the unit domain. Computed as CGAL does, on the translated coordinates.
inline constexpr double kOneSheetEdge2 = 0.166;
inline bool edge_too_long_for_one_sheet(const Point2& a, TorusOffset oa, const Point2& b, TorusOffset ob) {
  const double dx = (b.x + ob.x) - (a.x + oa.x);
  const double dy = (b.y + ob.y) - (a.y + oa.y);
  return dx * dx + dy * dy > kOneSheetEdge2;
}

}  // namespace fpo::gen
