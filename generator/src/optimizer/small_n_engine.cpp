// SPDX-License-Identifier: GPL-3.0-or-later
#include "optimizer/small_n_engine.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "optimizer/flat_optimizer.h"
#include "optimizer/tiled_optimizer.h"
#include "triangulation/torus_triangulation.h"

namespace fpo::gen {
namespace {

std::unique_ptr<TiledFarthestPointOptimizer> tiled_start(const PointList& start) {
  // A margin from the grid's bound of the largest circle, if the points are
  // distinct (the tiled engine refuses repeats below margin 1): one build of
  // fewer copies than margin 1's nine per point.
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

// The flat triangulation of `start`, if its faces come out of one plain
// triangulation and it is exactly Delaunay and under the small-circle
// condition; else null (the tiled engine starts instead).
std::unique_ptr<FlatOptimizer> flat_start(const PointList& start) {
  // Only the torus's faces are needed: the faces' margin (smaller than the
  // tiled engine's own), and no circle queue.
  const double margin = kFacesMarginPerRadius * empty_circle_radius_bound(start);
  std::vector<TorusFace> faces;
  if (!(margin < 1) || !plain_torus_faces(start, margin, faces)) return nullptr;
  std::unique_ptr<FlatOptimizer> flat;
  try {
    flat =
        std::make_unique<FlatOptimizer>(start, faces, SearchScope::Global, TorusTriangulation::Validity::SmallCircles);
  } catch (const std::invalid_argument&) {
    return nullptr;  // the faces did not close up
  }
  if (flat->largest_radius2_bound() >= FlatOptimizer::kSmallCircleLimit2) return nullptr;
  // The faces are the torus's Delaunay triangulation only if the margin
  // covered them: the exact check decides.
  if (!flat->triangulation().check().empty()) return nullptr;
  return flat;
}

}  // namespace

SmallNEngine::SmallNEngine(const PointList& start) : flat_(flat_start(start)) {
  if (flat_) {
    ++counters_.to_flat;
    return;
  }
  tiled_ = tiled_start(start);
  try_flat();
}

SmallNEngine::~SmallNEngine() = default;

void SmallNEngine::try_flat() {
  // The flat triangulation would refuse its first move (n <= 10 mostly):
  // skip the export.
  const double r = tiled_->largest_circle_radius();
  if (r * r >= FlatOptimizer::kSmallCircleLimit2) return;
  std::vector<TorusFace> faces;
  if (!tiled_->export_faces(faces)) return;
  std::unique_ptr<FlatOptimizer> flat;
  try {
    flat = std::make_unique<FlatOptimizer>(tiled_->points(), faces, SearchScope::Global,
                                           TorusTriangulation::Validity::SmallCircles);
  } catch (const std::invalid_argument&) {
    return;  // the faces did not close up: stay tiled
  }
  if (flat->largest_radius2_bound() >= FlatOptimizer::kSmallCircleLimit2) return;
  // The tiled engine decides on its copies' rounded coordinates; the flat
  // triangulation must be Delaunay by the exact predicates on the torus.
  if (!flat->triangulation().check().empty()) return;
  flat_ = std::move(flat);
  tiled_.reset();
  ++counters_.to_flat;
}

MoveReport SmallNEngine::move_point(std::uint32_t index) {
  if (index >= size()) throw std::out_of_range("point index out of range");
  if (flat_) {
    try {
      ++counters_.flat_moves;
      return flat_->move_point(index);
    } catch (const FlatOptimizer::LeavesValidity&) {
      // The points are as before this move: the tiled engine replays it.
      --counters_.flat_moves;
      const double margin = kTiledStartMarginPerRadius * std::sqrt(flat_->largest_radius2_bound());
      tiled_ = std::make_unique<TiledFarthestPointOptimizer>(flat_->points(), std::min(1.0, margin));
      flat_.reset();
      ++counters_.to_tiled;
    }
  }
  ++counters_.tiled_moves;
  return tiled_->move_point(index);
}

std::size_t SmallNEngine::run_pass() {
  std::size_t moved = 0;
  const auto n = static_cast<std::uint32_t>(size());
  for (std::uint32_t i = 0; i < n; ++i) moved += move_point(i).moved ? 1 : 0;
  end_pass();
  return moved;
}

std::size_t SmallNEngine::run_pass(const std::vector<std::uint32_t>& order) {
  std::size_t moved = 0;
  for (const std::uint32_t i : order) moved += move_point(i).moved ? 1 : 0;
  end_pass();
  return moved;
}

void SmallNEngine::end_pass() {
  if (!tiled_) return;
  tiled_->end_pass();
  try_flat();
}

std::size_t SmallNEngine::size() const { return flat_ ? flat_->size() : tiled_->size(); }
const PointList& SmallNEngine::points() const { return flat_ ? flat_->points() : tiled_->points(); }
EdgeMindists SmallNEngine::edge_mindists() const { return flat_ ? flat_->edge_mindists() : tiled_->edge_mindists(); }
std::string SmallNEngine::check_invariants() const {
  return flat_ ? flat_->check_invariants() : tiled_->check_invariants();
}

}  // namespace fpo::gen
