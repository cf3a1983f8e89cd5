// SPDX-License-Identifier: GPL-3.0-or-later
#include "optimizer/flat_optimizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace fpo::gen {
namespace {

// As in farthest_point_optimizer.cpp: the move rule and the queue order must be the same.
constexpr double kMinRelativeGain = 1e-13;

struct CandidateLess {
  template <class C>
  bool operator()(const C& a, const C& b) const {
    if (a.radius2 != b.radius2) return a.radius2 < b.radius2;
    return a.stamp > b.stamp;
  }
};

}  // namespace

FlatOptimizer::FlatOptimizer(const PointList& points, const std::vector<TorusFace>& faces, SearchScope scope)
    : triangulation_(points, faces), scope_(scope), stamps_(triangulation_.face_capacity(), 0) {
  if (scope_ == SearchScope::Global) rebuild_queue();
}

void FlatOptimizer::set_scope(SearchScope scope) {
  if (scope == scope_) return;
  scope_ = scope;
  if (scope == SearchScope::Global) {
    rebuild_queue();
  } else {
    heap_.clear();
    heap_.shrink_to_fit();
  }
}

void FlatOptimizer::stamp_and_push(std::uint32_t f) {
  stamps_[f] = next_stamp_++;
  heap_.push_back({triangulation_.circle(f).radius2, stamps_[f], f});
  std::push_heap(heap_.begin(), heap_.end(), CandidateLess());
}

void FlatOptimizer::rebuild_queue() {
  ++counters_.full_rebuilds;
  heap_.clear();
  for (std::uint32_t f = 0; f < triangulation_.face_capacity(); ++f) {
    if (!triangulation_.face_alive(f)) continue;
    stamps_[f] = next_stamp_++;
    heap_.push_back({triangulation_.circle(f).radius2, stamps_[f], f});
  }
  std::make_heap(heap_.begin(), heap_.end(), CandidateLess());
}

const FlatOptimizer::Candidate& FlatOptimizer::largest_queued_circle() {
  // Dead entries pile up; compact when they outnumber the live ones 3:1.
  if (heap_.size() > 4 * 2 * size() + 1024) {
    heap_.erase(std::remove_if(heap_.begin(), heap_.end(), [&](const Candidate& c) { return !is_live(c); }),
                heap_.end());
    std::make_heap(heap_.begin(), heap_.end(), CandidateLess());
  }
  while (!is_live(heap_.front())) {
    std::pop_heap(heap_.begin(), heap_.end(), CandidateLess());
    heap_.pop_back();
    ++counters_.stale_pops;
  }
  return heap_.front();
}

MoveReport FlatOptimizer::move_point(std::uint32_t index) {
  if (broken_) throw std::logic_error("FlatOptimizer used after it left the 1-sheeted covering");
  MoveReport report;
  bool star_too_big = false;
  const double before2 = triangulation_.squared_mindist(index, star_too_big);
  report.mindist_before = std::sqrt(before2);
  const Point2 old_position = triangulation_.points()[index];
  TorusOffset old_offset;
  if (!triangulation_.remove(index, hole_, old_offset)) throw LeavesOneSheet();  // nothing changed

  std::uint32_t best = hole_.front();
  double best_radius2 = -1;
  if (scope_ == SearchScope::Global) {
    for (const std::uint32_t f : hole_) stamp_and_push(f);
    const Candidate& top = largest_queued_circle();
    best = top.face;
    best_radius2 = top.radius2;
  } else if (star_too_big) {
    // CGAL removes such a star in its 9-sheeted covering, where the CGAL
    // optimizer's hole search is global: do the same.
    for (std::uint32_t f = 0; f < triangulation_.face_capacity(); ++f) {
      if (!triangulation_.face_alive(f)) continue;
      const double r2 = triangulation_.circle(f).radius2;
      if (r2 > best_radius2) {
        best_radius2 = r2;
        best = f;
      }
    }
  } else {
    for (const std::uint32_t f : hole_) {
      const double r2 = triangulation_.circle(f).radius2;
      if (r2 > best_radius2) {
        best_radius2 = r2;
        best = f;
      }
    }
  }

  const bool improves = best_radius2 > before2 * (1 + 2 * kMinRelativeGain);
  Point2 target = old_position;
  std::uint32_t face = hole_.front();
  TorusOffset offset = old_offset;
  if (improves) {
    const TorusCircle circle = triangulation_.circle(best);
    target = {wrap01(circle.center.x), wrap01(circle.center.y)};
    // The centre's copy near the face: its wrapped point plus whole periods.
    offset = {static_cast<std::int8_t>(circle.frame_x + static_cast<int>(std::floor(circle.center.x))),
              static_cast<std::int8_t>(circle.frame_y + static_cast<int>(std::floor(circle.center.y)))};
    face = best;
  }
  if (!triangulation_.insert(index, target, face, offset, star_)) {
    broken_ = true;
    throw LeavesOneSheet();  // the points are still as before the move
  }
  if (triangulation_.face_capacity() > stamps_.size()) stamps_.resize(triangulation_.face_capacity(), 0);
  if (scope_ == SearchScope::Global)
    for (const std::uint32_t f : star_) stamp_and_push(f);

  ++counters_.moves_tried;
  report.moved = improves;
  report.mindist_after = improves ? std::sqrt(best_radius2) : report.mindist_before;
  if (improves) ++counters_.moves_made;
  return report;
}

EdgeMindists FlatOptimizer::edge_mindists() const {
  std::vector<double> local2(size(), std::numeric_limits<double>::infinity());
  for (std::uint32_t f = 0; f < triangulation_.face_capacity(); ++f) {
    if (!triangulation_.face_alive(f)) continue;
    const TorusCorner c[3] = {triangulation_.corner(f, 0), triangulation_.corner(f, 1), triangulation_.corner(f, 2)};
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      const double d2 = torus_distance2(c[i], c[j]);
      local2[c[i].id] = std::min(local2[c[i].id], d2);
      local2[c[j].id] = std::min(local2[c[j].id], d2);
    }
  }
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

std::string FlatOptimizer::check_invariants() const {
  std::string failure = triangulation_.check();
  if (!failure.empty()) return failure;
  for (std::size_t i = 0; i < size(); ++i) {
    const Point2& p = points()[i];
    if (!(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1)) return "point " + std::to_string(i) + " lies outside [0,1)^2";
    if (!triangulation_.vertex_alive(static_cast<std::uint32_t>(i)))
      return "point " + std::to_string(i) + " is no vertex";
  }
  if (scope_ != SearchScope::Global) return "";
  double largest = 0;
  for (std::uint32_t f = 0; f < triangulation_.face_capacity(); ++f)
    if (triangulation_.face_alive(f)) largest = std::max(largest, triangulation_.circle(f).radius2);
  double top = -1;
  for (const Candidate& c : heap_)
    if (is_live(c)) top = std::max(top, c.radius2);
  if (top != largest) {
    std::ostringstream out;
    out << "queue top radius^2 " << top << " differs from the largest circle " << largest;
    return out.str();
  }
  return "";
}

}  // namespace fpo::gen
