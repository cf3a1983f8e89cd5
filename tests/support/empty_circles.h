// SPDX-License-Identifier: MIT
// The brute-force Delaunay check of the flat torus triangulation, shared by
// its tests and the small-n engine's.
#pragma once

#include <cstdint>
#include <string>

#include "triangulation/torus_predicates.h"
#include "triangulation/torus_triangulation.h"

namespace fpo_test {

// Every live face's circle against every point in the 4 x 4 copies around
// the face's frame: none strictly inside (exact predicates). O(n^2). "" when
// all are empty, else which point lies in which face's circle.
inline std::string brute_force_empty_circles(const fpo::gen::TorusTriangulation& t) {
  const fpo::gen::PointList& points = t.points();
  for (std::uint32_t f = 0; f < t.face_capacity(); ++f) {
    if (!t.face_alive(f)) continue;
    for (std::uint32_t q = 0; q < points.size(); ++q)
      for (int dx = -1; dx <= 2; ++dx)
        for (int dy = -1; dy <= 2; ++dy) {
          const fpo::gen::TorusOffset oq{static_cast<std::int8_t>(dx), static_cast<std::int8_t>(dy)};
          if (fpo::gen::torus_side_of_circle(points[t.vertex(f, 0)], points[t.vertex(f, 1)], points[t.vertex(f, 2)],
                                             points[q], t.offset(f, 0), t.offset(f, 1), t.offset(f, 2), oq) > 0)
            return "point " + std::to_string(q) + " lies inside the circle of face " + std::to_string(f);
        }
  }
  return "";
}

}  // namespace fpo_test
