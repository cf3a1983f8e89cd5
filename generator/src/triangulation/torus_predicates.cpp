// SPDX-License-Identifier: GPL-3.0-or-later
// The exact fallback of torus_predicates.h's static filter: CGAL's
// filtered-exact predicates with periodic offsets (EPICK), which see the
// translated points exactly.
#include "triangulation/torus_predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Periodic_2_Delaunay_triangulation_traits_2.h>

namespace fpo::gen {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Traits = CGAL::Periodic_2_Delaunay_triangulation_traits_2<Kernel>;
using CgalPoint = Kernel::Point_2;
using CgalOffset = Traits::Offset;

// The default domain is the unit square, as ours.
const Traits& traits() {
  static const Traits instance;
  return instance;
}

inline CgalPoint cgal(const Point2& p) { return CgalPoint(p.x, p.y); }
inline CgalOffset cgal(TorusOffset o) { return CgalOffset(o.x, o.y); }

}  // namespace

int torus_orientation_exact(const Point2& p, const Point2& q, const Point2& r, TorusOffset op, TorusOffset oq,
                            TorusOffset orr) {
  // One common translation changes no sign: the kernel's plain predicate
  // decides exactly on the untranslated points.
  if (op == oq && oq == orr) return static_cast<int>(CGAL::orientation(cgal(p), cgal(q), cgal(r)));
  static const auto orientation = traits().orientation_2_object();
  return static_cast<int>(orientation(cgal(p), cgal(q), cgal(r), cgal(op), cgal(oq), cgal(orr)));
}

int torus_side_of_circle_exact(const Point2& p, const Point2& q, const Point2& r, const Point2& s, TorusOffset op,
                               TorusOffset oq, TorusOffset orr, TorusOffset os) {
  // CGAL: ON_POSITIVE_SIDE (+1) is inside a counterclockwise circle.
  if (op == oq && oq == orr && orr == os)
    return static_cast<int>(CGAL::side_of_oriented_circle(cgal(p), cgal(q), cgal(r), cgal(s)));
  static const auto side = traits().side_of_oriented_circle_2_object();
  return static_cast<int>(side(cgal(p), cgal(q), cgal(r), cgal(s), cgal(op), cgal(oq), cgal(orr), cgal(os)));
}

}  // namespace fpo::gen
