// SPDX-License-Identifier: GPL-3.0-or-later
// What the FPO engine (fpo_engine.h) asks of a back-end: the three
// triangulations it runs on (FlatOptimizer, FarthestPointOptimizer on CGAL's
// periodic triangulation, TiledFarthestPointOptimizer on CGAL's plain one of
// the points and their copies) answer the same questions, decide a move by
// the same rule (move_rule.h) and order their circles alike (circle_queue.h),
// so the engine drives any of them the same way.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "optimizer/engine_types.h"
#include "torus/point.h"

namespace fpo::gen {

class FpoBackend {
 public:
  virtual ~FpoBackend() = default;

  // Removes point `index` (0 <= index < size()) and inserts it at the centre
  // of the largest empty circle of the scope, if that circle beats its
  // nearest-neighbour distance; else it stays. The flat back-end throws
  // FlatOptimizer::LeavesValidity, the points unchanged, where the move would
  // leave its validity condition.
  virtual MoveReport move_point(std::uint32_t index) = 0;
  // Where the next moves look (the tiled back-end searches globally only).
  virtual void set_scope(SearchScope scope) = 0;
  // After every pass: bookkeeping that waits for a pass's end (the tiled
  // back-end shrinks its margin).
  virtual void end_pass() {}
  // A hint that point `index` moves soon; changes nothing.
  virtual void prefetch(std::uint32_t /*index*/) const {}

  virtual std::size_t size() const = 0;
  // Current positions, indexed as the start points were.
  virtual const PointList& points() const = 0;
  virtual const OptimizerCounters& counters() const = 0;
  virtual EdgeMindists edge_mindists() const = 0;
  // The back-end's own invariants; "" when all hold.
  virtual std::string check_invariants() const = 0;
  // "flat", "cgal" or "tiled": for labels and messages.
  virtual const char* name() const = 0;

 protected:
  FpoBackend() = default;
  FpoBackend(const FpoBackend&) = default;
  FpoBackend& operator=(const FpoBackend&) = default;
};

}  // namespace fpo::gen
