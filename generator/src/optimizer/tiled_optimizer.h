// SPDX-License-Identifier: GPL-3.0-or-later
// Farthest-point optimization for small n: the torus unrolled into the plane.
//
// CGAL's periodic triangulation stays in its 9-sheeted covering while the
// points are few or badly spread, and rebuilds its bookkeeping after every
// change there (n = 48: ~0.7 ms per move). This engine instead keeps a plain
// Delaunay triangulation (CGAL, EPICK: exact predicates) of the points and
// of their toroidal copies that fall within a margin m around the unit
// square, [-m, 1+m)^2, and takes the largest empty circle from a queue of
// its candidate faces (those whose circle is centred in the unit square). docs/internals/small-n.md has the
// argument why the circles it sees are exactly the torus's empty circles.
//
// No CGAL header is reachable from here; only tiled_optimizer.cpp pays
// CGAL's compile time.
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

// Counters of the tiled engine over its lifetime.
struct TiledCounters {
  std::uint64_t moves_tried = 0;
  std::uint64_t moves_made = 0;
  std::uint64_t rebuilds = 0;          // triangulation rebuilt for a new margin
  std::uint64_t start_duplicates = 0;  // coincident start points placed at the farthest point
};

// The margin rule (docs/internals/small-n.md): the engine keeps its margin at
// kTiledMarginSlack times twice the largest empty circle R (the bound its
// correctness needs; the slack absorbs rounding), and a margin that must grow
// grows by kTiledGrowFactor more.
inline constexpr double kTiledMarginSlack = 1.05;
inline constexpr double kTiledGrowFactor = 1.3;
// A tiled engine started (or rebuilt) from an upper bound R of the largest
// circle: margin kTiledStartMarginPerRadius * R (2 * 1.05 * 1.3), the margin
// it would grow to itself, so it does not grow at once.
inline constexpr double kTiledStartMarginPerRadius = 2 * kTiledMarginSlack * kTiledGrowFactor;
// The torus's faces alone (plain_torus_faces) need 2 R, and the slack.
inline constexpr double kFacesMarginPerRadius = 2 * kTiledMarginSlack;

// An upper bound of the largest empty circle's radius on the torus, O(n):
// (J + 2) h / sqrt(2) on a grid of cell side h with about 4 cells a point,
// J the side of its largest square block of empty cells (a disk of radius r
// holds a block of floor(r sqrt(2) / h) - 1 cells); where that gives
// nothing, sqrt(2) / k for the finest k x k grid (k <= sqrt(n)) whose cells
// all hold a point; 1 if neither bounds it. docs/internals/small-n.md.
double empty_circle_radius_bound(const PointList& points);
// The full-grid bound alone (as empty_circle_radius_bound was before the
// block bound): the tiled engine's start margin keeps it, so the runs that
// start tiled stay bit for bit those of before.
double full_grid_radius_bound(const PointList& points);

// The torus's Delaunay faces, as TiledFarthestPointOptimizer::export_faces
// gives them, from one plain Delaunay triangulation of the points and their
// copies in [-margin, 1 + margin)^2, without the engine's circle queue:
// cheaper when the faces are all a caller needs. The faces are the torus's
// if margin >= 2 R (R the largest empty circle); a caller that only knows a
// bound checks them (TorusTriangulation::check()). False (and no faces) if
// the points are fewer than 2, outside [0,1)^2 or repeated, the margin is
// not in (0, 1), a face holds two copies of one point, or the faces are not 2n.
bool plain_torus_faces(const PointList& points, double margin, std::vector<TorusFace>& faces);

// Global FPO (every move goes to the largest empty circle of the torus) on
// the unrolled torus. Valid for every n >= 2; made for small n (each point
// has up to nine copies, and every copy moves with it).
class TiledFarthestPointOptimizer {
 public:
  // `start` holds n >= 2 points in [0,1)^2; coincident points are allowed
  // (each repeat goes to the farthest point at once). Throws
  // std::invalid_argument otherwise.
  explicit TiledFarthestPointOptimizer(const PointList& start);
  // Starts from `start` (distinct points) with a margin of `margin` (capped
  // at 1) instead of 1: cheaper when the caller knows an upper bound R of
  // the largest empty circle's radius (any margin >= R shows that circle, and
  // the engine then keeps its margin >= 2.1 R as usual, growing it at once if
  // needed; it shrinks only after a pass). small_n_engine.h passes a multiple
  // of the flat triangulation's bound or of empty_circle_radius_bound().
  TiledFarthestPointOptimizer(const PointList& start, double margin);
  ~TiledFarthestPointOptimizer();
  TiledFarthestPointOptimizer(const TiledFarthestPointOptimizer&) = delete;
  TiledFarthestPointOptimizer& operator=(const TiledFarthestPointOptimizer&) = delete;

  // Moves every point once, in index order; returns how many moved.
  std::size_t run_pass();
  // Moves the points in `order` (indices below size()) in that order.
  std::size_t run_pass(const std::vector<std::uint32_t>& order);
  MoveReport move_point(std::uint32_t index);
  // What run_pass does after its moves: shrinks the margin if it is more
  // than needed. For callers that run a pass by move_point.
  void end_pass();

  std::size_t size() const;
  const PointList& points() const;
  const TiledCounters& counters() const;
  // Global and average nearest-neighbour distance, read off the Delaunay
  // edges of the original points.
  EdgeMindists edge_mindists() const;
  // The current margin m (1 means all nine copies of every point).
  double margin() const;
  // The largest empty circle's radius after the last move or pass.
  double largest_circle_radius() const;

  // The faces of the torus triangulation (each once, corners counterclockwise
  // with their offsets, in the plane's Delaunay order), for the flat
  // triangulation; false (and no faces) if a face holds two copies of one
  // point. O(n).
  bool export_faces(std::vector<TorusFace>& faces) const;

  // Checks the triangulation (CGAL is_valid), that every point and each of
  // its copies inside the margin is a vertex at its position, that the
  // margin covers twice the largest empty circle, and that every original
  // point's mindist read off the triangulation equals brute force.
  // Returns "" when all hold, else what failed. O(n^2).
  std::string check_invariants() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fpo::gen
