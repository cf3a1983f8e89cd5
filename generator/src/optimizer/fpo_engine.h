// SPDX-License-Identifier: GPL-3.0-or-later
// FPO on either triangulation behind one interface: the flat one
// (flat_optimizer.h) by default, CGAL's Periodic_2_Delaunay_triangulation_2
// (farthest_point_optimizer.h) as the reference and wherever the flat one is not valid.
// Both make the same moves (tests/generator/test_flat_triangulation.cpp), so the choice
// changes speed, not output.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "optimizer/engine_types.h"
#include "torus/point.h"

namespace fpo::gen {

class FarthestPointOptimizer;
class FlatOptimizer;
class StripPass;

enum class TriangulationKind {
  Flat,  // flat arrays while in the 1-sheeted covering, CGAL otherwise
  Cgal,  // CGAL throughout
};

// "flat" or "cgal"; throws std::invalid_argument otherwise.
TriangulationKind parse_triangulation(const std::string& name);
const char* triangulation_name(TriangulationKind kind);

class FpoEngine {
 public:
  // Builds CGAL's triangulation of `start` (which also spreads coincident
  // points); with Flat, hands it to the flat triangulation if it is in the
  // 1-sheeted covering. A move that would leave that covering is replayed on
  // a CGAL triangulation of the current points, which serves from then on.
  FpoEngine(const PointList& start, SearchScope scope, TriangulationKind kind = TriangulationKind::Flat);
  ~FpoEngine();
  FpoEngine(const FpoEngine&) = delete;
  FpoEngine& operator=(const FpoEngine&) = delete;

  SearchScope scope() const { return scope_; }
  void set_scope(SearchScope scope);

  std::size_t run_pass();
  std::size_t run_pass(const std::vector<std::uint32_t>& order);
  // A strip pass (optimizer/strip_pass.h) on `threads` threads, the same
  // bits for any count: while the flat triangulation serves a Local scope;
  // otherwise (Global scope, or CGAL after a hand-over) run_pass().
  std::size_t run_strip_pass(unsigned threads);
  MoveReport move_point(std::uint32_t index);

  std::size_t size() const;
  const PointList& points() const;
  // Summed over both triangulations when the flat one handed over.
  OptimizerCounters counters() const;
  EdgeMindists edge_mindists() const;
  std::string check_invariants() const;

  // Which triangulation serves now.
  TriangulationKind active() const { return flat_ ? TriangulationKind::Flat : TriangulationKind::Cgal; }
  // How often the flat triangulation handed over (0 or 1).
  std::uint32_t handovers() const { return handovers_; }

  // Direct access for tests; null when not active.
  const FlatOptimizer* flat() const { return flat_.get(); }
  const FarthestPointOptimizer* cgal() const { return cgal_.get(); }

 private:
  SearchScope scope_;
  std::unique_ptr<FlatOptimizer> flat_;
  std::unique_ptr<FarthestPointOptimizer> cgal_;
  std::unique_ptr<StripPass> strips_;  // made with flat_, for its thread count
  unsigned strip_threads_ = 0;
  OptimizerCounters carried_;  // counters of a flat triangulation that handed over
  std::uint32_t handovers_ = 0;
};

}  // namespace fpo::gen
