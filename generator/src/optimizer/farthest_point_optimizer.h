// SPDX-License-Identifier: GPL-3.0-or-later
// Farthest-point optimization on the unit torus (Schlömer, Heck, Deussen 2011)
// on CGAL's periodic Delaunay triangulation: the reference engine
// (`--triangulation cgal`) and the fallback of the flat one (fpo_engine.h).
// Also the types every engine shares (MoveReport, SearchScope, counters).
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

#include "torus/point.h"

namespace fpo::gen {

struct TorusFace;

// What one move did, for tests and statistics.
struct MoveReport {
  double mindist_before = 0;  // the point's nearest-neighbour distance before the move
  double mindist_after = 0;   // ... and after (the empty circle's radius if it moved)
  bool moved = false;
};

// Mindists read off the triangulation: every nearest neighbour is a Delaunay
// neighbour, so these are exact up to rounding, and O(n) with a small constant.
struct EdgeMindists {
  double d_min = 0;  // global mindist
  double d_avg = 0;  // average over points of the distance to the nearest other point
};

// Counters over the optimizer's lifetime.
struct OptimizerCounters {
  std::uint64_t moves_tried = 0;
  std::uint64_t moves_made = 0;
  std::uint64_t full_rebuilds = 0;     // bookkeeping rebuilt from scratch (9-sheeted covering)
  std::uint64_t stale_pops = 0;        // dead entries discarded from the circle queue
  std::uint64_t queue_refills = 0;     // flat triangulation: the circle queue's floor lowered (O(faces))
  std::uint64_t start_duplicates = 0;  // coincident start points placed at the farthest point
  std::uint64_t hole_choices = 0;      // flat, Global: moves whose circle was in the point's own hole
  std::uint64_t bound_moves = 0;       // flat, Global: moves made in bound mode
  std::uint64_t bound_scans = 0;       // ... and of these, the ones that scanned every face
  std::uint64_t stars_kept = 0;        // flat: moves that kept the point's neighbours (no removal)
};

// Where a removed point may go.
enum class SearchScope {
  // The centre of the largest empty circumcircle of the whole triangulation
  // (the paper's main algorithm). The circle queue (a max-heap of
  // circumcircles) keeps a move at O(log n).
  Global,
  // The centre of the largest circumcircle among the faces that fill the
  // point's own hole (the paper's local variant, Variant::Local): O(1) per
  // move, no queue. In CGAL's 9-sheeted covering (tiny n) it searches
  // globally instead.
  Local,
};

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
