// SPDX-License-Identifier: GPL-3.0-or-later
// The one FPO driver: it runs moves and passes on a back-end (fpo_backend.h)
// and hands over between two of them by a rule, the Engine:
//
//   Engine::Fpo     the flat triangulation in CGAL's 1-sheeted covering
//                   (Validity::OneSheet); a move that would leave it is
//                   replayed on CGAL's periodic triangulation of the current
//                   points, which serves from then on. TriangulationKind::Cgal:
//                   CGAL's throughout (the reference).
//   Engine::SmallN  the flat triangulation while every empty circle is below
//                   radius 1/4 (Validity::SmallCircles); a move it refuses is
//                   replayed on the tiled engine (CGAL's plain triangulation
//                   of the points and their copies), which hands its faces
//                   back to the flat one after any pass that ends under the
//                   condition. Global search only (docs/internals/small-n.md).
//
// Every back-end makes the same moves where it is valid (the same move rule,
// circles and queue order), so the back-end changes speed, not output
// (tests/generator/test_flat_triangulation.cpp, test_small_n_engine.cpp).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "optimizer/engine_types.h"
#include "torus/point.h"

namespace fpo::gen {

class FpoBackend;
class FlatOptimizer;
class StripPass;
class TiledFarthestPointOptimizer;

enum class TriangulationKind {
  Flat,  // flat arrays while valid, the fallback otherwise
  Cgal,  // CGAL's periodic triangulation throughout (Engine::Fpo only)
};

// "flat" or "cgal"; throws std::invalid_argument otherwise.
TriangulationKind parse_triangulation(const std::string& name);
const char* triangulation_name(TriangulationKind kind);

// The hand-over rule (above); choose_engine() (optimize.h) picks it.
enum class Engine { SmallN, Fpo };

class FpoEngine {
 public:
  // Engine::Fpo from `start` (coincident points allowed: they are spread).
  FpoEngine(const PointList& start, SearchScope scope, TriangulationKind kind = TriangulationKind::Flat);
  // Either rule. Engine::SmallN takes SearchScope::Global and
  // TriangulationKind::Flat only (std::invalid_argument otherwise).
  FpoEngine(const PointList& start, Engine engine, SearchScope scope = SearchScope::Global,
            TriangulationKind kind = TriangulationKind::Flat);
  ~FpoEngine();
  FpoEngine(const FpoEngine&) = delete;
  FpoEngine& operator=(const FpoEngine&) = delete;

  Engine engine() const { return engine_; }
  SearchScope scope() const { return scope_; }
  void set_scope(SearchScope scope);

  // A pass in index order or in `order`; then the back-end's end of pass and
  // (Engine::SmallN, on the tiled engine) a hand-over to the flat one if the
  // points allow it.
  std::size_t run_pass();
  std::size_t run_pass(const std::vector<std::uint32_t>& order);
  // A strip pass (optimizer/strip_pass.h) on `threads` threads, the same
  // bits for any count: while the flat triangulation serves a Local scope;
  // otherwise run_pass().
  std::size_t run_strip_pass(unsigned threads);
  // One move; hands over to the fallback if the flat back-end refuses it,
  // never back to the flat one (a pass's end does).
  MoveReport move_point(std::uint32_t index);

  std::size_t size() const;
  const PointList& points() const;
  // Summed over every back-end that served (OptimizerCounters::operator+=),
  // with the hand-overs.
  OptimizerCounters counters() const;
  EdgeMindists edge_mindists() const;
  std::string check_invariants() const;

  // Whether the flat triangulation serves now, and the serving back-end's
  // name ("flat", "cgal", "tiled").
  bool on_flat() const { return flat_ != nullptr; }
  const char* backend_name() const;

  // Direct access for tests; null when not serving.
  const FlatOptimizer* flat() const { return flat_.get(); }
  const FpoBackend* fallback() const { return fallback_.get(); }

 private:
  void start_fpo(const PointList& start, TriangulationKind kind);
  void start_small_n(const PointList& start);
  void hand_over_from_flat();
  void end_pass();
  // Engine::SmallN, on the tiled engine: the flat triangulation takes over
  // if the points allow it.
  void return_to_flat();
  FpoBackend& active() const;

  Engine engine_;
  SearchScope scope_;
  std::unique_ptr<FlatOptimizer> flat_;
  // The fallback while it serves: CGAL's periodic triangulation (Engine::Fpo)
  // or the tiled engine (Engine::SmallN; tiled_ is then the same object).
  std::unique_ptr<FpoBackend> fallback_;
  TiledFarthestPointOptimizer* tiled_ = nullptr;
  std::unique_ptr<StripPass> strips_;  // made with flat_, for its thread count
  unsigned strip_threads_ = 0;
  OptimizerCounters carried_;  // of the back-ends that served before, and the hand-overs
};

}  // namespace fpo::gen
