// SPDX-License-Identifier: GPL-3.0-or-later
// Farthest-point optimization on the unit torus (Schlömer, Heck, Deussen 2011)
// on CGAL's periodic Delaunay triangulation: the reference engine
// (`--triangulation cgal`) and the fallback of the flat one (fpo_engine.h).
//
// No CGAL header is reachable from here, so only farthest_point_optimizer.cpp
// pays CGAL's compile time (the flat triangulation reaches CGAL through
// torus_predicates.cpp, the tiled engine through tiled_optimizer.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "optimizer/engine_types.h"
#include "torus/point.h"

namespace fpo::gen {

struct TorusFace;

// Each point, in turn, is removed and re-inserted at the farthest point of its
// scope, if that circle's radius exceeds the point's current nearest-neighbour
// distance; otherwise it goes back where it was.
class FarthestPointOptimizer {
 public:
  // `start` holds n >= 2 points in [0,1)^2. Coincident points are allowed:
  // each repeat is placed at the (global) farthest point right away, so no
  // point is lost.
  explicit FarthestPointOptimizer(const PointList& start, SearchScope scope = SearchScope::Global);
  ~FarthestPointOptimizer();
  FarthestPointOptimizer(const FarthestPointOptimizer&) = delete;
  FarthestPointOptimizer& operator=(const FarthestPointOptimizer&) = delete;

  SearchScope scope() const;
  // Switching to Global builds the circle queue (O(n log n)); to Local frees it.
  void set_scope(SearchScope scope);

  // Moves every point once, in index order. Returns how many moved.
  std::size_t run_pass();
  // Moves the points in `order` (indices, each once per pass) in that order.
  std::size_t run_pass(const std::vector<std::uint32_t>& order);

  // Moves one point (0 <= index < size()).
  MoveReport move_point(std::uint32_t index);

  std::size_t size() const;
  // Current positions, indexed as the start points were.
  const PointList& points() const;
  const OptimizerCounters& counters() const;
  EdgeMindists edge_mindists() const;

  // The faces of the triangulation, corners counterclockwise with their
  // offsets, while it is in the 1-sheeted covering; false (and no faces) in
  // the 9-sheeted one. For the flat triangulation and for tests.
  bool export_faces(std::vector<TorusFace>& faces) const;

  // Checks the triangulation (CGAL is_valid), that every point is a vertex at
  // its recorded position in [0,1), and (Global scope) that the queue's top
  // is the true largest circumcircle. Returns "" when all hold, else what
  // failed. O(n).
  std::string check_invariants() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fpo::gen
