// SPDX-License-Identifier: GPL-3.0-or-later
#include "optimizer/fpo_engine.h"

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

// The flat triangulation of a start from a plain Delaunay triangulation of the
// points and their copies within a margin (the tiled engine's, fewer copies
// than CGAL's 9-sheeted start), if the points are distinct, the margin from
// the grid's bound below 1 and the result in the 1-sheeted covering and
// exactly Delaunay; else null. Its triangulation is CGAL's (Delaunay
// triangulations of points in general position are unique), so the moves are.
std::unique_ptr<FlatOptimizer> flat_from_tiled(const PointList& start, SearchScope scope) {
  const double margin = kTiledStartMarginPerRadius * empty_circle_radius_bound(start);
  if (!(margin < 1)) return nullptr;
  try {
    const TiledFarthestPointOptimizer tiled(start, margin);
    std::vector<TorusFace> faces;
    if (!tiled.export_faces(faces)) return nullptr;
    for (const TorusFace& f : faces)
      for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        if (edge_too_long_for_one_sheet(start[f.vertex[i]], f.offset[i], start[f.vertex[j]], f.offset[j]))
          return nullptr;
      }
    auto flat = std::make_unique<FlatOptimizer>(start, faces, scope);
    if (!flat->triangulation().check().empty()) return nullptr;
    return flat;
  } catch (const std::invalid_argument&) {
    return nullptr;  // repeated points (CGAL spreads them) or faces that do not close up
  }
}

}  // namespace

FpoEngine::FpoEngine(const PointList& start, SearchScope scope, TriangulationKind kind) : scope_(scope) {
  if (kind == TriangulationKind::Flat) {
    flat_ = flat_from_tiled(start, scope);
    if (flat_) return;
  }
  // The flat triangulation needs no queue from CGAL: build CGAL's without one.
  cgal_ = std::make_unique<FarthestPointOptimizer>(start, kind == TriangulationKind::Flat ? SearchScope::Local : scope);
  if (kind != TriangulationKind::Flat) return;
  std::vector<TorusFace> faces;
  if (!cgal_->export_faces(faces)) {
    cgal_->set_scope(scope);
    return;
  }
  carried_ = cgal_->counters();
  flat_ = std::make_unique<FlatOptimizer>(cgal_->points(), faces, scope);
  cgal_.reset();
}

FpoEngine::~FpoEngine() = default;

void FpoEngine::set_scope(SearchScope scope) {
  scope_ = scope;
  if (flat_)
    flat_->set_scope(scope);
  else
    cgal_->set_scope(scope);
}

MoveReport FpoEngine::move_point(std::uint32_t index) {
  if (index >= size()) throw std::out_of_range("point index out of range");
  if (flat_) {
    try {
      return flat_->move_point(index);
    } catch (const FlatOptimizer::LeavesValidity&) {
      // The points are as before this move: CGAL takes over from them.
      carried_ += flat_->counters();
      cgal_ = std::make_unique<FarthestPointOptimizer>(flat_->points(), scope_);
      flat_.reset();
      strips_.reset();
      ++handovers_;
    }
  }
  return cgal_->move_point(index);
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
  return moved;
}

std::size_t FpoEngine::run_pass(const std::vector<std::uint32_t>& order) {
  std::size_t moved = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (flat_ && k + kPrefetchAhead < order.size() && order[k + kPrefetchAhead] < size())
      flat_->prefetch(order[k + kPrefetchAhead]);
    moved += move_point(order[k]).moved ? 1 : 0;
  }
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
  // Phase 3, one by one (a move may hand over to CGAL).
  for (const std::uint32_t i : left) moved += move_point(i).moved ? 1 : 0;
  return moved;
}

std::size_t FpoEngine::size() const { return flat_ ? flat_->size() : cgal_->size(); }
const PointList& FpoEngine::points() const { return flat_ ? flat_->points() : cgal_->points(); }

OptimizerCounters FpoEngine::counters() const {
  OptimizerCounters sum = flat_ ? flat_->counters() : cgal_->counters();
  sum += carried_;
  return sum;
}

EdgeMindists FpoEngine::edge_mindists() const { return flat_ ? flat_->edge_mindists() : cgal_->edge_mindists(); }
std::string FpoEngine::check_invariants() const {
  return flat_ ? flat_->check_invariants() : cgal_->check_invariants();
}

}  // namespace fpo::gen
