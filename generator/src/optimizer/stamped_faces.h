// SPDX-License-Identifier: GPL-3.0-or-later
// What the two back-ends on CGAL triangulations (the periodic one,
// farthest_point_optimizer.cpp, and the tiled engine, tiled_optimizer.cpp)
// share: a face base with a stamp, and the flood that finds the faces filling
// a removed vertex's hole. Templates only: no CGAL header is reachable from here.
#pragma once

#include <cstdint>
#include <vector>

namespace fpo::gen {

// A face base with a stamp that names one incarnation of a face. CGAL's
// remove() recycles the faces of a low-degree vertex in place, so a face
// handle alone does not identify a triangle; a stamp renewed whenever a
// face's vertices may have changed does.
template <class Gt, class Fb>
class StampedFaceBase : public Fb {
 public:
  template <class Tds2>
  struct Rebind_TDS {
    using Fb2 = typename Fb::template Rebind_TDS<Tds2>::Other;
    using Other = StampedFaceBase<Gt, Fb2>;
  };
  using Fb::Fb;
  std::uint64_t stamp = 0;  // 0: never stamped (a face CGAL just created)
};

// Stamps are counters far below 2^62; the top values mark faces during a
// hole flood.
inline constexpr std::uint64_t kOuterFlag = 1ULL << 63;
inline constexpr std::uint64_t kInHole = kOuterFlag - 1;

// An edge of a vertex's link: the face outside the star (it survives the
// removal) and its edge on the hole's boundary.
template <class FaceHandle>
struct HoleBoundaryEdge {
  FaceHandle outer;
  int index;
};

// The boundary edge across the link edge of a star face f, opposite its corner i.
template <class FaceHandle>
HoleBoundaryEdge<FaceHandle> boundary_edge(FaceHandle f, int i) {
  const FaceHandle outer = f->neighbor(i);
  return {outer, outer->index(f)};
}

// After the removal: the faces that fill the hole, flooded from across each
// boundary edge without crossing back out (among them any faces remove()
// recycled in place). Outer faces are flagged for the flood by a high stamp
// bit (restored here); hole faces get the sentinel stamp kInHole (the
// caller renews or clears it).
template <class FaceHandle>
void flood_hole(const std::vector<HoleBoundaryEdge<FaceHandle>>& boundary, std::vector<FaceHandle>& hole) {
  for (const auto& edge : boundary) edge.outer->stamp |= kOuterFlag;
  hole.clear();
  auto add = [&](FaceHandle f) {
    if ((f->stamp & kOuterFlag) == 0 && f->stamp != kInHole) {
      f->stamp = kInHole;
      hole.push_back(f);
    }
  };
  for (const auto& edge : boundary) add(edge.outer->neighbor(edge.index));
  for (std::size_t i = 0; i < hole.size(); ++i)
    for (int e = 0; e < 3; ++e) add(hole[i]->neighbor(e));
  for (const auto& edge : boundary) edge.outer->stamp &= ~kOuterFlag;
}

}  // namespace fpo::gen
