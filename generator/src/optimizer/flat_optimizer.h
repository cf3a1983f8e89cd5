// SPDX-License-Identifier: GPL-3.0-or-later
// Farthest-point optimization on the flat torus triangulation
// (torus_triangulation.h): the same moves as FarthestPointOptimizer (CGAL),
// the same move rule and circle queue, without CGAL's per-element overhead.
// Valid while the triangulation stays in the 1-sheeted covering; a move that
// would leave it throws LeavesValidity before changing any point, so a caller
// can replay it on the CGAL triangulation (fpo_engine.h does).
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "optimizer/circle_queue.h"
#include "optimizer/engine_types.h"
#include "torus/point.h"
#include "triangulation/torus_triangulation.h"

namespace fpo::gen {

class FlatOptimizer {
 public:
  // The move would leave the triangulation's validity condition (the
  // 1-sheeted covering, or with Validity::SmallCircles circles below 1/4).
  struct LeavesValidity : std::runtime_error {
    LeavesValidity() : std::runtime_error("the move would leave the flat triangulation's validity condition") {}
  };

  // With Validity::SmallCircles (Global scope only) a move is refused before
  // its removal while the largest circle's radius^2 is at least this: 1/16
  // (radius 1/4, torus_triangulation.h) less a margin for its rounding.
  static constexpr double kSmallCircleLimit2 = 0.0625 * (1 - 1e-9);

  // `faces` triangulate `points` (FarthestPointOptimizer::export_faces,
  // TiledFarthestPointOptimizer::export_faces).
  FlatOptimizer(const PointList& points, const std::vector<TorusFace>& faces, SearchScope scope,
                TorusTriangulation::Validity validity = TorusTriangulation::Validity::OneSheet);

  SearchScope scope() const { return scope_; }
  void set_scope(SearchScope scope);

  // Moves one point. After LeavesValidity the points are as before the move
  // and this optimizer must not be used again (its triangulation lost the
  // point's star).
  MoveReport move_point(std::uint32_t index);

  // ---- Zone moves (strip passes, optimizer/strip_pass.h) ----
  // One thread's scratch: its triangulation workspace, hole and star lists,
  // and its counts, added to counters() by add_zone_counts().
  struct ZoneScratch {
    TorusTriangulation::Workspace workspace;
    std::vector<std::uint32_t> hole, star;
    std::uint64_t tried = 0, made = 0, kept = 0;
  };
  ZoneScratch make_zone_scratch() { return {triangulation_.make_workspace(), {}, {}, 0, 0, 0}; }
  enum class ZoneMove { Moved, Stayed, Deferred };
  // A Local move of point `index` that reads and writes only faces of
  // `zone` (TorusTriangulation::Zone), so moves in different zones may run
  // at once. Deferred: the move would reach outside the zone, need the
  // global search (star_too_big) or leave the validity condition; the
  // points and the triangulation are then as before (the point went back
  // where it was). Local scope only.
  ZoneMove move_point_in_zone(std::uint32_t index, const TorusTriangulation::Zone& zone, ZoneScratch& scratch);
  void add_zone_counts(ZoneScratch& scratch);

  // A hint before moving point `index` soon (fpo_engine.cpp: two moves
  // ahead); changes nothing.
  void prefetch(std::uint32_t index) const { triangulation_.prefetch_star(index); }

  std::size_t size() const { return triangulation_.number_of_vertices(); }
  const PointList& points() const { return triangulation_.points(); }
  const OptimizerCounters& counters() const { return counters_; }
  EdgeMindists edge_mindists() const;
  const TorusTriangulation& triangulation() const { return triangulation_; }
  // Global scope: an upper bound of the largest empty circle's radius^2, the
  // largest circle seen after the last removal (a re-insertion only shrinks
  // circles), or at the start. Still valid after LeavesValidity.
  double largest_radius2_bound() const { return largest_radius2_bound_; }

  // The triangulation's check(), the points in [0,1), and (Global) the queue
  // top against the largest circle by brute force. "" when all hold.
  std::string check_invariants() const;

 private:
  using QueueEntry = CircleEntry<std::uint32_t>;
  bool is_live(const QueueEntry& e) const { return triangulation_.face_alive(e.face) && stamps_[e.face] == e.stamp; }
  // A Local move after plan_removal() (TorusTriangulation): the planned
  // hole's largest circle; no gain: nothing changes; else the move keeps the
  // star (move_within_star) or removes and inserts. inserted = false: the
  // insertion was refused after the removal (the point is out, old_offset
  // its offset in the frame of hole.front()).
  struct LocalMove {
    bool moved = false;
    bool kept_star = false;  // moved without a removal (move_within_star)
    bool inserted = true;
    double radius2 = 0;
    TorusOffset old_offset;
  };
  LocalMove local_move(std::uint32_t index, double mindist2, TorusTriangulation::Workspace& workspace,
                       const TorusTriangulation::Zone* zone, std::vector<std::uint32_t>& hole,
                       std::vector<std::uint32_t>& star);
  // The largest circle of a planned hole and its index k.
  TorusCircle largest_planned_circle(const TorusTriangulation::Workspace& workspace, std::size_t& index) const;
  bool bound_move_keeping_star(std::uint32_t index, double mindist2, TorusTriangulation::Workspace& workspace,
                               MoveReport& report);
  // Small circles: throws LeavesValidity (nothing changed) while the
  // largest circle is too big for a removal.
  void refuse_if_circles_too_big();
  // Global, after the removal: queues the hole's faces and returns the
  // largest circle's face (bound mode or heap) and its radius^2.
  std::uint32_t global_circle_after_removal(double& radius2);
  // The largest circle of every face, by a scan (radius2 starts at -1).
  std::uint32_t largest_circle_anywhere(double& radius2) const;
  // Global, after the insertion: queues the new star's faces, keeps the
  // bound mode's bound, enters or leaves bound mode.
  void queue_new_star();
  // A move's last step: the counters and the report's result.
  void finish_move(MoveReport& report, bool moved, double radius2);
  // Bound mode: back to the heap once its scans cost more than the heap.
  void leave_bound_mode_if_scans_cost();
  void stamp_and_queue(std::uint32_t f);
  QueueEntry scan_largest_circle() const;
  void enter_bound_mode();
  void leave_bound_mode();
  void rebuild_queue();
  void refill_queue();
  const QueueEntry& largest_queued_circle();

  TorusTriangulation triangulation_;
  SearchScope scope_;
  // The circle queue (Global scope): a max-heap that holds every live face
  // whose circle has radius^2 >= queue_floor_ (and dead entries, discarded
  // when they surface). Faces below the floor wait in radius2_ only; when the
  // heap runs out of live entries, refill_queue() lowers the floor. The top is
  // the same as that of a heap of every face (the same radius^2 and stamp
  // order), at a fraction of the heap's size.
  CircleQueue<std::uint32_t> queue_;
  double queue_floor_ = 0;
  std::vector<std::uint64_t> stamps_;  // per face
  std::vector<double> radius2_;        // per face: its circle's radius^2 when stamped (Global scope)
  std::vector<double> scratch_;        // refill_queue's selection
  // Bound mode (Global scope): once the set is spread, the largest circle
  // after a removal is nearly always in the point's own hole (then Global
  // and Local choose alike). Instead of the heap, bound2_ >= the radius^2 of
  // every face (grown by each new face, exact after a scan): a hole circle
  // above it is the top; otherwise a scan of every face finds it. The same
  // choices as the heap (same radius^2 and stamp order), fewer pushes and pops.
  bool bound_mode_ = false;
  double bound2_ = 0;
  std::uint64_t hole_run_ = 0;     // heap mode: moves in a row whose circle was in the hole
  std::uint64_t bound_moves_ = 0;  // bound mode: moves since entering
  std::uint64_t bound_scans_ = 0;  // ... and of these, the scans
  std::uint64_t next_stamp_ = 1;
  double largest_radius2_bound_ = 0;
  OptimizerCounters counters_;
  bool broken_ = false;
  std::vector<std::uint32_t> hole_, star_;
};

}  // namespace fpo::gen
