// SPDX-License-Identifier: GPL-3.0-or-later
#include "optimizer/fpo_engine.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "optimizer/farthest_point_optimizer.h"
#include "optimizer/flat_optimizer.h"
#include "optimizer/strip_pass.h"
#include "optimizer/tiled_optimizer.h"
#include "triangulation/torus_triangulation.h"

namespace fpo::gen {

TriangulationKind parse_triangulation(const std::string& name) {
  if (name == "flat") return TriangulationKind::Flat;
  if (name == "cgal") return TriangulationKind::Cgal;
  throw std::invalid_argument("unknown triangulation '" + name + "' (known: flat, cgal)");
}

const char* triangulation_name(TriangulationKind kind) { return kind == TriangulationKind::Flat ? "flat" : "cgal"; }

namespace {

using Validity = TorusTriangulation::Validity;

// The flat back-end on `faces` of `points` if they close up, (SmallCircles)
// every circle is below radius 1/4, and the exact predicates find it
// Delaunay on the torus (a caller's faces may come from rounded copies or
// from a margin that only a bound chose); else null.
std::unique_ptr<FlatOptimizer> checked_flat(const PointList& points, const std::vector<TorusFace>& faces,
                                            SearchScope scope, Validity validity) {
  std::unique_ptr<FlatOptimizer> flat;
  try {
    flat = std::make_unique<FlatOptimizer>(points, faces, scope, validity);
  } catch (const std::invalid_argument&) {
    return nullptr;  // the faces did not close up
  }
  if (validity == Validity::SmallCircles && flat->largest_radius2_bound() >= FlatOptimizer::kSmallCircleLimit2)
    return nullptr;
  if (!flat->triangulation().check().empty()) return nullptr;
  return flat;
}

// Engine::Fpo's start: the flat triangulation from a plain Delaunay
// triangulation of the points and their copies within a margin (the tiled
// engine's, fewer copies than CGAL's 9-sheeted start), if the points are
// distinct, the margin from the grid's bound below 1 and the result in the
// 1-sheeted covering; else null. Its triangulation is CGAL's (Delaunay
// triangulations of points in general position are unique), so the moves are.
std::unique_ptr<FlatOptimizer> one_sheet_flat_from_tiled(const PointList& start, SearchScope scope) {
  const double margin = kTiledStartMarginPerRadius * empty_circle_radius_bound(start);
  if (!(margin < 1)) return nullptr;
  std::vector<TorusFace> faces;
  try {
    const TiledFarthestPointOptimizer tiled(start, margin);
    if (!tiled.export_faces(faces)) return nullptr;
  } catch (const std::invalid_argument&) {
    return nullptr;  // repeated points (CGAL spreads them)
  }
  for (const TorusFace& f : faces)
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      if (edge_too_long_for_one_sheet(start[f.vertex[i]], f.offset[i], start[f.vertex[j]], f.offset[j])) return nullptr;
    }
  return checked_flat(start, faces, scope, Validity::OneSheet);
}

// Engine::SmallN's flat start: only the torus's faces are needed, so the
// faces' margin (smaller than the tiled engine's own) and no circle queue.
std::unique_ptr<FlatOptimizer> small_circle_flat_start(const PointList& start) {
  const double margin = kFacesMarginPerRadius * empty_circle_radius_bound(start);
  std::vector<TorusFace> faces;
  if (!(margin < 1) || !plain_torus_faces(start, margin, faces)) return nullptr;
  return checked_flat(start, faces, SearchScope::Global, Validity::SmallCircles);
}

// Engine::SmallN's tiled start: a margin from the grid's bound of the
// largest circle if the points are distinct (the tiled engine refuses
// repeats below margin 1): one build of fewer copies than margin 1's nine
// per point.
std::unique_ptr<TiledFarthestPointOptimizer> tiled_start(const PointList& start) {
  const double margin = kTiledStartMarginPerRadius * full_grid_radius_bound(start);
  if (margin < 1) {
    try {
      return std::make_unique<TiledFarthestPointOptimizer>(start, margin);
    } catch (const std::invalid_argument&) {
      // repeated points: margin 1 below
    }
  }
  return std::make_unique<TiledFarthestPointOptimizer>(start);
}

// Engine::SmallN's return after a tiled pass: the flat triangulation of the
// tiled engine's faces if every circle is below 1/4, else null. The tiled
// engine decides on its copies' rounded coordinates; checked_flat() asks
// the exact predicates on the torus.
std::unique_ptr<FlatOptimizer> small_circle_flat_from(const TiledFarthestPointOptimizer& tiled) {
  // The flat triangulation would refuse its first move (n <= 10 mostly):
  // skip the export.
  const double r = tiled.largest_circle_radius();
  if (r * r >= FlatOptimizer::kSmallCircleLimit2) return nullptr;
  std::vector<TorusFace> faces;
  if (!tiled.export_faces(faces)) return nullptr;
  return checked_flat(tiled.points(), faces, SearchScope::Global, Validity::SmallCircles);
}

// A served back-end's counters, carried on once it retires.
void carry(OptimizerCounters& carried, const FpoBackend& backend, bool fallback) {
  carried += backend.counters();
  if (fallback) carried.fallback_moves += backend.counters().moves_tried;
}

}  // namespace

FpoEngine::FpoEngine(const PointList& start, SearchScope scope, TriangulationKind kind)
    : FpoEngine(start, Engine::Fpo, scope, kind) {}

FpoEngine::FpoEngine(const PointList& start, Engine engine, SearchScope scope, TriangulationKind kind)
    : engine_(engine), scope_(scope) {
  if (engine == Engine::Fpo) {
    start_fpo(start, kind);
    return;
  }
  if (scope != SearchScope::Global || kind != TriangulationKind::Flat)
    throw std::invalid_argument("the small-n engine searches globally on the flat and tiled triangulations only");
  start_small_n(start);
}

FpoEngine::~FpoEngine() = default;

void FpoEngine::start_fpo(const PointList& start, TriangulationKind kind) {
  if (kind == TriangulationKind::Flat) {
    flat_ = one_sheet_flat_from_tiled(start, scope_);
    if (flat_) {
      ++carried_.to_flat;
      return;
    }
  }
  // The flat triangulation needs no queue from CGAL: build CGAL's without one.
  auto cgal =
      std::make_unique<FarthestPointOptimizer>(start, kind == TriangulationKind::Flat ? SearchScope::Local : scope_);
  std::vector<TorusFace> faces;
  if (kind != TriangulationKind::Flat || !cgal->export_faces(faces)) {
    cgal->set_scope(scope_);
    fallback_ = std::move(cgal);
    return;
  }
  carry(carried_, *cgal, false);
  flat_ = std::make_unique<FlatOptimizer>(cgal->points(), faces, scope_);
  ++carried_.to_flat;
}

void FpoEngine::start_small_n(const PointList& start) {
  flat_ = small_circle_flat_start(start);
  if (flat_) {
    ++carried_.to_flat;
    return;
  }
  auto tiled = tiled_start(start);
  tiled_ = tiled.get();
  fallback_ = std::move(tiled);
  return_to_flat();
}

void FpoEngine::set_scope(SearchScope scope) {
  if (engine_ == Engine::SmallN && scope != SearchScope::Global)
    throw std::invalid_argument("the small-n engine searches globally only");
  scope_ = scope;
  active().set_scope(scope);
}

FpoBackend& FpoEngine::active() const {
  if (flat_) return *flat_;
  return *fallback_;
}

void FpoEngine::hand_over_from_flat() {
  // The points are as before the refused move: the fallback starts from them.
  carry(carried_, *flat_, false);
  ++carried_.from_flat;
  if (engine_ == Engine::Fpo) {
    fallback_ = std::make_unique<FarthestPointOptimizer>(flat_->points(), scope_);
  } else {
    const double margin = kTiledStartMarginPerRadius * std::sqrt(flat_->largest_radius2_bound());
    auto tiled = std::make_unique<TiledFarthestPointOptimizer>(flat_->points(), std::min(1.0, margin));
    tiled_ = tiled.get();
    fallback_ = std::move(tiled);
  }
  flat_.reset();
  strips_.reset();
}

MoveReport FpoEngine::move_point(std::uint32_t index) {
  // The flat back-end is named by its own (final) type: its calls here are
  // direct, the hot path of every pass.
  if (index >= (flat_ ? flat_->size() : fallback_->size())) throw std::out_of_range("point index out of range");
  if (flat_) {
    try {
      return flat_->move_point(index);
    } catch (const FlatOptimizer::LeavesValidity&) {
      hand_over_from_flat();
    }
  }
  return fallback_->move_point(index);
}

void FpoEngine::end_pass() {
  if (!fallback_) return;
  fallback_->end_pass();
  // Engine::Fpo keeps CGAL once it took over; Engine::SmallN tries the flat
  // triangulation again.
  if (engine_ == Engine::SmallN) return_to_flat();
}

void FpoEngine::return_to_flat() {
  flat_ = small_circle_flat_from(*tiled_);
  if (!flat_) return;
  carry(carried_, *fallback_, true);
  ++carried_.to_flat;
  fallback_.reset();
  tiled_ = nullptr;
}

// The pass loops hint the flat triangulation a few moves ahead: at large n a
// move's first loads (the point and its star) are cache misses otherwise.
constexpr std::size_t kPrefetchAhead = 2;

std::size_t FpoEngine::run_pass() {
  std::size_t moved = 0;
  const auto n = static_cast<std::uint32_t>(size());
  for (std::uint32_t i = 0; i < n; ++i) {
    if (flat_ && i + kPrefetchAhead < n) flat_->prefetch(i + static_cast<std::uint32_t>(kPrefetchAhead));
    moved += move_point(i).moved ? 1 : 0;
  }
  end_pass();
  return moved;
}

std::size_t FpoEngine::run_pass(const std::vector<std::uint32_t>& order) {
  std::size_t moved = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (flat_ && k + kPrefetchAhead < order.size() && order[k + kPrefetchAhead] < size())
      flat_->prefetch(order[k + kPrefetchAhead]);
    moved += move_point(order[k]).moved ? 1 : 0;
  }
  end_pass();
  return moved;
}

std::size_t FpoEngine::run_strip_pass(unsigned threads) {
  if (!flat_ || scope_ != SearchScope::Local) return run_pass();
  if (!strips_ || strip_threads_ != threads) {
    strips_ = std::make_unique<StripPass>(*flat_, threads);
    strip_threads_ = threads;
  }
  std::size_t moved = 0;
  const std::vector<std::uint32_t> left = strips_->run(*flat_, moved);
  // Phase 3, one by one (a move may hand over to the fallback).
  for (const std::uint32_t i : left) moved += move_point(i).moved ? 1 : 0;
  end_pass();
  return moved;
}

std::size_t FpoEngine::size() const { return active().size(); }
const PointList& FpoEngine::points() const { return active().points(); }

OptimizerCounters FpoEngine::counters() const {
  OptimizerCounters sum = carried_;
  carry(sum, active(), !flat_);
  return sum;
}

EdgeMindists FpoEngine::edge_mindists() const { return active().edge_mindists(); }
std::string FpoEngine::check_invariants() const { return active().check_invariants(); }
const char* FpoEngine::backend_name() const { return active().name(); }

}  // namespace fpo::gen
