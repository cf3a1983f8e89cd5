// SPDX-License-Identifier: GPL-3.0-or-later
// The types every FPO back-end shares (the CGAL periodic one, the flat
// triangulation, the tiled engine) and the engines that drive them: what a
// move did, where a removed point may go, the mindists read off a
// triangulation, and the counters.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace fpo::gen {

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

  // From each point's squared nearest-neighbour distance, in index order
  // (the sum's order: every back-end adds the same way).
  static EdgeMindists from_squared(const std::vector<double>& local2) {
    EdgeMindists result;
    result.d_min = std::numeric_limits<double>::infinity();
    double sum = 0;
    for (const double d2 : local2) {
      const double d = std::sqrt(d2);
      result.d_min = std::min(result.d_min, d);
      sum += d;
    }
    result.d_avg = sum / static_cast<double>(local2.size());
    return result;
  }
};

// Counters over an optimizer's lifetime.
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

  // Every field: the counts of a back-end that handed over, carried on.
  OptimizerCounters& operator+=(const OptimizerCounters& c) {
    moves_tried += c.moves_tried;
    moves_made += c.moves_made;
    full_rebuilds += c.full_rebuilds;
    stale_pops += c.stale_pops;
    queue_refills += c.queue_refills;
    start_duplicates += c.start_duplicates;
    hole_choices += c.hole_choices;
    bound_moves += c.bound_moves;
    bound_scans += c.bound_scans;
    stars_kept += c.stars_kept;
    return *this;
  }
};

// Where a removed point may go.
enum class SearchScope {
  // The centre of the largest empty circumcircle of the whole triangulation
  // (the paper's main algorithm). The circle queue (circle_queue.h) keeps a
  // move at O(log n).
  Global,
  // The centre of the largest circumcircle among the faces that fill the
  // point's own hole (the paper's local variant, Variant::Local): O(1) per
  // move, no queue. In CGAL's 9-sheeted covering (tiny n) it searches
  // globally instead.
  Local,
};

}  // namespace fpo::gen
