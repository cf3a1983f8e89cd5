// SPDX-License-Identifier: GPL-3.0-or-later
// The one CGAL typedef block for periodic Delaunay triangulations of the unit
// torus (EPICK kernel, a point index as vertex info), and the offset-aware
// face geometry the optimizer and Lloyd's method both read. Include it only
// from the few .cpp files that must see CGAL: its headers compile slowly.
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Periodic_2_Delaunay_triangulation_2.h>
#include <CGAL/Periodic_2_Delaunay_triangulation_traits_2.h>
#include <CGAL/Periodic_2_triangulation_face_base_2.h>
#include <CGAL/Periodic_2_triangulation_vertex_base_2.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cstdint>

#include "torus/point.h"

namespace fpo::gen::cgal {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Traits = CGAL::Periodic_2_Delaunay_triangulation_traits_2<Kernel>;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, Traits,
                                                               CGAL::Periodic_2_triangulation_vertex_base_2<Traits>>;
using PlainFaceBase = CGAL::Periodic_2_triangulation_face_base_2<Traits>;

// The triangulation over a face base: PlainFaceBase, or one of ours that
// derives from it and rebinds through Rebind_TDS (as CGAL's examples do).
template <class FaceBase = PlainFaceBase>
using PeriodicDelaunay =
    CGAL::Periodic_2_Delaunay_triangulation_2<Traits, CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>>;

// Vertex i of face f as the face sees it: the stored point plus the face's
// periodic offset, in units of the unit domain, in either covering. In the
// 1-sheeted covering the offset is two bits (bit 1: x, bit 0: y), read
// directly: the hottest geometry outside CGAL.
template <class Triangulation>
inline Point2 face_point(const Triangulation& t, typename Triangulation::Face_handle f, int i) {
  const auto& p = f->vertex(i)->point();
  if (t.is_1_cover()) {
    const int off = f->offset(i);
    return {p.x() + ((off >> 1) & 1), p.y() + (off & 1)};
  }
  const auto o = t.get_offset(f, i);
  return {p.x() + o.x(), p.y() + o.y()};
}

// The circumcentre of (a, b, c) relative to a: computed relative to a to keep
// the cancellation small.
inline Point2 circumcentre_from(const Point2& a, const Point2& b, const Point2& c) {
  const double bx = b.x - a.x, by = b.y - a.y;
  const double cx = c.x - a.x, cy = c.y - a.y;
  const double d = 2 * (bx * cy - by * cx);
  const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  return {(cy * b2 - by * c2) / d, (bx * c2 - cx * b2) / d};
}

struct Circle {
  Point2 center;  // not wrapped into [0,1)
  double radius2 = 0;
};

inline Circle circumcircle(const Point2& a, const Point2& b, const Point2& c) {
  const Point2 u = circumcentre_from(a, b, c);
  return {{a.x + u.x, a.y + u.y}, u.x * u.x + u.y * u.y};
}

}  // namespace fpo::gen::cgal
