// SPDX-License-Identifier: GPL-3.0-or-later
// FPO below kSmallNEngineBelowN points (optimize.h): the flat torus
// triangulation (flat_optimizer.h) wherever it is valid, the tiled engine
// (tiled_optimizer.h) where it is not.
//
// The flat triangulation needs CGAL's 1-sheeted covering (every edge^2 at
// most kOneSheetEdge2); a random start of a few dozen points often is not in
// it, a well-spread set of n >= ~20 mostly is. So a run starts on the tiled
// engine, hands its faces to the flat triangulation after any pass that ends
// in the covering, and goes back to the tiled engine (rebuilt from the
// current points, replaying the move) when a move would leave it. Both
// engines search globally (the paper's main algorithm), whatever the variant.
// No CGAL header is reachable from here. docs/internals/small-n.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "optimizer/engine_types.h"
#include "torus/point.h"

namespace fpo::gen {

class FlatOptimizer;
class TiledFarthestPointOptimizer;

struct SmallNCounters {
  std::uint64_t flat_moves = 0;   // moves made or tried on the flat triangulation
  std::uint64_t tiled_moves = 0;  // ... and on the tiled engine
  std::uint32_t to_flat = 0;      // hand-overs tiled -> flat
  std::uint32_t to_tiled = 0;     // hand-overs flat -> tiled (a move would leave the covering)
};

class SmallNEngine {
 public:
  // `start`: n >= 2 points in [0,1)^2, coincident points allowed (as the
  // tiled engine takes them).
  explicit SmallNEngine(const PointList& start);
  ~SmallNEngine();
  SmallNEngine(const SmallNEngine&) = delete;
  SmallNEngine& operator=(const SmallNEngine&) = delete;

  // A pass, then (on the tiled engine) a hand-over to the flat triangulation
  // if the points allow it.
  std::size_t run_pass();
  std::size_t run_pass(const std::vector<std::uint32_t>& order);
  // One move; never changes engine towards flat (run_pass does).
  MoveReport move_point(std::uint32_t index);

  std::size_t size() const;
  const PointList& points() const;
  EdgeMindists edge_mindists() const;
  // The active engine's check_invariants(). "" when all hold.
  std::string check_invariants() const;

  bool on_flat() const { return flat_ != nullptr; }
  const SmallNCounters& counters() const { return counters_; }
  const FlatOptimizer* flat() const { return flat_.get(); }

 private:
  // After a pass on the tiled engine: its bookkeeping, then a hand-over try.
  void end_pass();
  void try_flat();

  std::unique_ptr<TiledFarthestPointOptimizer> tiled_;
  std::unique_ptr<FlatOptimizer> flat_;
  SmallNCounters counters_;
};

}  // namespace fpo::gen
