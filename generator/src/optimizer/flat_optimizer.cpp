// SPDX-License-Identifier: GPL-3.0-or-later
#include "optimizer/flat_optimizer.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

#include "optimizer/move_rule.h"

namespace fpo::gen {
namespace {

// A refill queues about this share of the faces (at least kMinQueued): the
// heap stays small enough for the cache, and a refill (O(faces)) comes
// rarely enough to cost little per move.
constexpr std::size_t kQueuedShare = 16;
constexpr std::size_t kMinQueued = 256;

// Bound mode (see flat_optimizer.h): entered after this many moves in a row
// went to a circle of the point's own hole; left for the heap once its scans
// (after kMinBoundMoves moves) cost more than kScanFacesPerMove face reads a
// move, about what the heap's pushes and pops cost.
constexpr std::uint64_t kEnterBoundRun = 64;
constexpr std::uint64_t kScanFacesPerMove = 64;
constexpr std::uint64_t kMinBoundMoves = 256;

// A circle's centre wrapped into [0,1)^2, and its copy's offset in the frame
// of the circle (its wrapped point plus whole periods).
Point2 wrapped_centre(const TorusCircle& circle) { return {wrap01(circle.center.x), wrap01(circle.center.y)}; }
TorusOffset centre_offset(const TorusCircle& circle) {
  return {static_cast<std::int8_t>(circle.frame_x + static_cast<int>(std::floor(circle.center.x))),
          static_cast<std::int8_t>(circle.frame_y + static_cast<int>(std::floor(circle.center.y)))};
}

}  // namespace

FlatOptimizer::FlatOptimizer(const PointList& points, const std::vector<TorusFace>& faces, SearchScope scope,
                             TorusTriangulation::Validity validity)
    : triangulation_(points, faces, validity),
      scope_(scope),
      stamps_(triangulation_.face_capacity(), 0),
      radius2_(triangulation_.face_capacity(), 0) {
  if (validity == TorusTriangulation::Validity::SmallCircles && scope != SearchScope::Global)
    throw std::invalid_argument("the small-circle flat triangulation needs the global search");
  if (scope_ == SearchScope::Global) rebuild_queue();
}

void FlatOptimizer::set_scope(SearchScope scope) {
  if (scope == scope_) return;
  if (triangulation_.validity() == TorusTriangulation::Validity::SmallCircles)
    throw std::logic_error("the small-circle flat triangulation needs the global search");
  scope_ = scope;
  if (scope == SearchScope::Global) {
    rebuild_queue();
  } else {
    queue_.release();
    bound_mode_ = false;
    hole_run_ = 0;
  }
}

void FlatOptimizer::stamp_and_queue(std::uint32_t f) {
  stamps_[f] = next_stamp_++;
  const double r2 = triangulation_.circle(f).radius2;
  radius2_[f] = r2;
  if (bound_mode_ || r2 < queue_floor_) return;
  queue_.push(r2, stamps_[f], f);
}

FlatOptimizer::QueueEntry FlatOptimizer::scan_largest_circle() const {
  // The heap's order: the largest radius^2, on ties the older stamp.
  QueueEntry top{-1, 0, 0};
  const auto faces = static_cast<std::uint32_t>(triangulation_.face_capacity());
  for (std::uint32_t f = 0; f < faces; ++f) {
    if (!triangulation_.face_alive(f)) continue;
    const double r2 = radius2_[f];
    if (r2 > top.radius2 || (r2 == top.radius2 && stamps_[f] < top.stamp)) top = {r2, stamps_[f], f};
  }
  return top;
}

void FlatOptimizer::enter_bound_mode() {
  bound_mode_ = true;
  bound2_ = scan_largest_circle().radius2;
  bound_moves_ = 0;
  bound_scans_ = 0;
  queue_.clear();
}

void FlatOptimizer::leave_bound_mode() {
  bound_mode_ = false;
  hole_run_ = 0;
  refill_queue();  // from the faces' radii and stamps as they are: the same order
}

void FlatOptimizer::rebuild_queue() {
  ++counters_.full_rebuilds;
  bound_mode_ = false;
  hole_run_ = 0;
  for (std::uint32_t f = 0; f < triangulation_.face_capacity(); ++f) {
    if (!triangulation_.face_alive(f)) continue;
    stamps_[f] = next_stamp_++;
    radius2_[f] = triangulation_.circle(f).radius2;
  }
  refill_queue();
  largest_radius2_bound_ = largest_queued_circle().radius2;
}

void FlatOptimizer::refill_queue() {
  // The floor: the radius^2 of about the k-th largest circle.
  scratch_.clear();
  for (std::uint32_t f = 0; f < triangulation_.face_capacity(); ++f)
    if (triangulation_.face_alive(f)) scratch_.push_back(radius2_[f]);
  const std::size_t k = std::min(scratch_.size(), std::max(kMinQueued, scratch_.size() / kQueuedShare));
  std::nth_element(scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(k - 1), scratch_.end(),
                   std::greater<double>());
  queue_floor_ = scratch_[k - 1];
  queue_.clear();
  for (std::uint32_t f = 0; f < triangulation_.face_capacity(); ++f)
    if (triangulation_.face_alive(f) && radius2_[f] >= queue_floor_) queue_.add(radius2_[f], stamps_[f], f);
  queue_.heapify();
  ++counters_.queue_refills;
}

const FlatOptimizer::QueueEntry& FlatOptimizer::largest_queued_circle() {
  if (const QueueEntry* top =
          queue_.top([&](const QueueEntry& e) { return is_live(e); }, counters_.stale_pops, queue_.heapified_size()))
    return *top;
  // No live face at or above the floor: the largest circle is below it.
  refill_queue();
  return queue_.entries().front();
}

MoveReport FlatOptimizer::move_point(std::uint32_t index) {
  // The paper's step for one point:
  //  1. Read the point's mindist off its star and plan its removal (the
  //     hole's Delaunay faces, TorusTriangulation::plan_removal).
  //  2. Find the largest empty circle in scope: Local, the largest of the
  //     hole's faces (local_move; global where CGAL would search globally,
  //     see star_too_big); Global, the circle queue's top after queueing the
  //     hole's faces (in bound mode first the planned hole's circles,
  //     bound_move_keeping_star).
  //  3. Move the point to that circle's centre if it gains (move_rule.h):
  //     within its star when its neighbours stay, else by removing and
  //     re-inserting it; without gain it stays (Global: removed and put back
  //     where it was, into a hole face at its old offset).
  //  4. Queue the faces of the new star (Global).
  // A step that would leave the validity condition throws LeavesValidity
  // before any point changed.
  if (broken_) throw std::logic_error("FlatOptimizer used after it left its validity condition");
  refuse_if_circles_too_big();
  MoveReport report;
  const Point2 old_position = triangulation_.points()[index];
  TorusTriangulation::StarGeometry star;
  TorusTriangulation::Workspace& workspace = triangulation_.own_workspace();
  if (!triangulation_.plan_removal(index, &star, workspace, nullptr)) throw LeavesValidity();  // nothing changed
  const double before2 = star.mindist2;
  report.mindist_before = std::sqrt(before2);
  if (scope_ == SearchScope::Local && !star.star_too_big) {
    // Local: the planned hole's circles decide, and most moves keep the star.
    const LocalMove local = local_move(index, star.mindist2, workspace, nullptr, hole_, star_);
    if (!local.inserted) {
      broken_ = true;
      throw LeavesValidity();  // the points are still as before the move
    }
    if (local.kept_star) ++counters_.stars_kept;
    finish_move(report, local.moved, local.radius2);
    return report;
  }
  if (scope_ == SearchScope::Global && bound_mode_ && bound_move_keeping_star(index, star.mindist2, workspace, report))
    return report;
  TorusOffset old_offset;
  triangulation_.commit_removal(index, hole_, old_offset, workspace);
  double best_radius2 = -1;
  // Local with a star too big (the rest went to local_move): CGAL removes
  // such a star in its 9-sheeted covering, where the CGAL optimizer's hole
  // search is global: do the same.
  const std::uint32_t best =
      scope_ == SearchScope::Global ? global_circle_after_removal(best_radius2) : largest_circle_anywhere(best_radius2);

  const bool improves = move_gains(best_radius2, before2);
  Point2 target = old_position;
  std::uint32_t face = hole_.front();
  TorusOffset offset = old_offset;
  if (improves) {
    const TorusCircle circle = triangulation_.circle(best);
    target = wrapped_centre(circle);
    offset = centre_offset(circle);
    face = best;
  }
  if (!triangulation_.insert(index, target, face, offset, star_)) {
    broken_ = true;
    throw LeavesValidity();  // the points are still as before the move
  }
  if (triangulation_.face_capacity() > stamps_.size()) {
    stamps_.resize(triangulation_.face_capacity(), 0);
    radius2_.resize(triangulation_.face_capacity(), 0);
  }
  if (scope_ == SearchScope::Global) queue_new_star();
  finish_move(report, improves, best_radius2);
  return report;
}

void FlatOptimizer::refuse_if_circles_too_big() {
  // Small circles: the removal needs every circle below radius 1/4 now.
  if (triangulation_.validity() != TorusTriangulation::Validity::SmallCircles) return;
  if (bound_mode_ && bound2_ >= kSmallCircleLimit2) bound2_ = scan_largest_circle().radius2;
  if ((bound_mode_ ? bound2_ : largest_queued_circle().radius2) >= kSmallCircleLimit2)
    throw LeavesValidity();  // nothing changed
}

std::uint32_t FlatOptimizer::global_circle_after_removal(double& radius2) {
  for (const std::uint32_t f : hole_) stamp_and_queue(f);
  QueueEntry top{-1, 0, 0};
  if (bound_mode_) {
    // The hole's largest circle (on ties the older stamp: the first in
    // hole_); if it beats the bound of every other face it is the top.
    for (const std::uint32_t f : hole_)
      if (radius2_[f] > top.radius2) top = {radius2_[f], stamps_[f], f};
    ++bound_moves_;
    ++counters_.bound_moves;
    if (!(top.radius2 > bound2_)) {
      top = scan_largest_circle();
      bound2_ = top.radius2;
      ++bound_scans_;
      ++counters_.bound_scans;
    }
  } else {
    top = largest_queued_circle();
  }
  radius2 = top.radius2;
  largest_radius2_bound_ = top.radius2;
  const bool in_hole = std::find(hole_.begin(), hole_.end(), top.face) != hole_.end();
  counters_.hole_choices += in_hole ? 1 : 0;
  hole_run_ = in_hole ? hole_run_ + 1 : 0;
  return top.face;
}

std::uint32_t FlatOptimizer::largest_circle_anywhere(double& radius2) const {
  std::uint32_t best = hole_.front();
  for (std::uint32_t f = 0; f < triangulation_.face_capacity(); ++f) {
    if (!triangulation_.face_alive(f)) continue;
    const double r2 = triangulation_.circle(f).radius2;
    if (r2 > radius2) {
      radius2 = r2;
      best = f;
    }
  }
  return best;
}

void FlatOptimizer::queue_new_star() {
  const std::uint64_t first_star_stamp = next_stamp_;
  for (const std::uint32_t f : star_) stamp_and_queue(f);
  if (bound_mode_) {
    // The bound covers every face: add the new star and the hole's faces
    // that survived the insertion (not restamped).
    for (const std::uint32_t f : star_) bound2_ = std::max(bound2_, radius2_[f]);
    for (const std::uint32_t f : hole_)
      if (triangulation_.face_alive(f) && stamps_[f] < first_star_stamp) bound2_ = std::max(bound2_, radius2_[f]);
    leave_bound_mode_if_scans_cost();
  } else if (hole_run_ >= kEnterBoundRun) {
    enter_bound_mode();
  }
}

void FlatOptimizer::finish_move(MoveReport& report, bool moved, double radius2) {
  ++counters_.moves_tried;
  if (moved) ++counters_.moves_made;
  report.moved = moved;
  report.mindist_after = moved ? std::sqrt(radius2) : report.mindist_before;
}

void FlatOptimizer::leave_bound_mode_if_scans_cost() {
  if (bound_moves_ >= kMinBoundMoves &&
      bound_scans_ * triangulation_.face_capacity() > bound_moves_ * kScanFacesPerMove)
    leave_bound_mode();
}

TorusCircle FlatOptimizer::largest_planned_circle(const TorusTriangulation::Workspace& workspace,
                                                  std::size_t& index) const {
  // The hole's order; the first of equal radii (the hole search's).
  TorusCircle best;
  best.radius2 = -1;
  for (std::size_t k = 0; k < triangulation_.planned_hole_size(workspace); ++k) {
    const TorusCircle circle = triangulation_.planned_hole_circle(workspace, k);
    if (circle.radius2 > best.radius2) {
      best = circle;
      index = k;
    }
  }
  return best;
}

bool FlatOptimizer::bound_move_keeping_star(std::uint32_t index, double mindist2,
                                            TorusTriangulation::Workspace& workspace, MoveReport& report) {
  // Bound mode after plan_removal(): when the planned hole's largest circle
  // beats the bound of every other face it is the top, as after a removal
  // (on ties the first in the hole, the heap's older stamp). Then a move
  // without gain changes nothing, and one that keeps the star restamps the
  // star's faces (their circles changed). Otherwise false, nothing changed:
  // the caller removes the point and searches as always.
  std::size_t best = 0;
  const TorusCircle best_circle = largest_planned_circle(workspace, best);
  const double best_radius2 = best_circle.radius2;
  if (!(best_radius2 > bound2_)) return false;
  const bool improves = move_gains(best_radius2, mindist2);
  if (improves) {
    // The planned circles' frame is the point's.
    if (!triangulation_.move_within_star(index, wrapped_centre(best_circle), centre_offset(best_circle), workspace))
      return false;
    ++counters_.stars_kept;
    for (const std::uint32_t f : triangulation_.planned_star_faces(workspace)) {
      stamp_and_queue(f);
      bound2_ = std::max(bound2_, radius2_[f]);
    }
  }
  ++bound_moves_;
  ++counters_.bound_moves;
  ++counters_.hole_choices;
  largest_radius2_bound_ = best_radius2;
  leave_bound_mode_if_scans_cost();
  finish_move(report, improves, best_radius2);
  return true;
}

FlatOptimizer::LocalMove FlatOptimizer::local_move(std::uint32_t index, double mindist2,
                                                   TorusTriangulation::Workspace& workspace,
                                                   const TorusTriangulation::Zone* zone,
                                                   std::vector<std::uint32_t>& hole, std::vector<std::uint32_t>& star) {
  // The largest circle of the planned hole.
  LocalMove result;
  std::size_t best = 0;
  const TorusCircle best_circle = largest_planned_circle(workspace, best);
  const double best_radius2 = best_circle.radius2;
  result.radius2 = best_radius2;
  // No gain: the point stays, and so does the triangulation (removing and
  // re-inserting it would make the same faces).
  if (!move_gains(best_radius2, mindist2)) return result;
  const Point2 target = wrapped_centre(best_circle);
  result.moved = true;
  // The planned circles' frame is the point's.
  if (triangulation_.move_within_star(index, target, centre_offset(best_circle), workspace)) {
    result.kept_star = true;
    return result;
  }
  // The star changes: remove, and insert into that hole face (its frame).
  TorusOffset old_offset;
  triangulation_.commit_removal(index, hole, old_offset, workspace);
  const std::uint32_t face = hole[best];
  if (triangulation_.insert(index, target, face, centre_offset(triangulation_.circle(face)), star, workspace, zone))
    return result;
  result.moved = false;
  result.inserted = false;
  result.old_offset = old_offset;
  return result;
}

FlatOptimizer::ZoneMove FlatOptimizer::move_point_in_zone(std::uint32_t index, const TorusTriangulation::Zone& zone,
                                                          ZoneScratch& z) {
  // move_point()'s steps for the Local scope, in the zone, with z's scratch.
  if (scope_ != SearchScope::Local) throw std::logic_error("zone moves are local moves");
  if (broken_) throw std::logic_error("FlatOptimizer used after it left its validity condition");
  const Point2 old_position = triangulation_.points()[index];
  TorusTriangulation::StarGeometry star;
  // Refuses a star too big for the local search too: nothing changed.
  if (!triangulation_.plan_removal(index, &star, z.workspace, &zone)) return ZoneMove::Deferred;
  const LocalMove local = local_move(index, star.mindist2, z.workspace, &zone, z.hole, z.star);
  if (!local.inserted) {
    // Outside the zone (or the validity condition): put the point back. Its
    // old star's faces and their neighbours are the zone's (checked by the
    // plan), and re-inserting it restores that star.
    if (!triangulation_.insert(index, old_position, z.hole.front(), local.old_offset, z.star, z.workspace, &zone))
      throw std::logic_error("a zone move could not put its point back");
    return ZoneMove::Deferred;
  }
  ++z.tried;
  if (local.kept_star) ++z.kept;
  if (!local.moved) return ZoneMove::Stayed;
  ++z.made;
  return ZoneMove::Moved;
}

void FlatOptimizer::add_zone_counts(ZoneScratch& z) {
  counters_.moves_tried += z.tried;
  counters_.moves_made += z.made;
  counters_.stars_kept += z.kept;
  z.tried = z.made = z.kept = 0;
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
  return EdgeMindists::from_squared(local2);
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
  if (bound_mode_) {
    for (std::uint32_t f = 0; f < triangulation_.face_capacity(); ++f) {
      if (!triangulation_.face_alive(f)) continue;
      const double r2 = triangulation_.circle(f).radius2;
      if (radius2_[f] != r2) return "face " + std::to_string(f) + " has a stale radius";
      if (r2 > bound2_) return "face " + std::to_string(f) + " exceeds the bound mode's bound";
    }
    return "";
  }
  // Every live face at or above the floor is queued once, with its circle.
  double largest = 0;
  std::size_t above_floor = 0;
  for (std::uint32_t f = 0; f < triangulation_.face_capacity(); ++f) {
    if (!triangulation_.face_alive(f)) continue;
    const double r2 = triangulation_.circle(f).radius2;
    if (radius2_[f] != r2) return "face " + std::to_string(f) + " has a stale radius";
    largest = std::max(largest, r2);
    above_floor += r2 >= queue_floor_ ? 1 : 0;
  }
  double top = -1;
  std::size_t live = 0;
  for (const QueueEntry& e : queue_.entries())
    if (is_live(e)) {
      top = std::max(top, e.radius2);
      ++live;
    }
  if (live != above_floor) {
    std::ostringstream out;
    out << live << " live queue entries for " << above_floor << " faces at or above the floor";
    return out.str();
  }
  if (above_floor > 0 && top != largest) {
    std::ostringstream out;
    out << "queue top radius^2 " << top << " differs from the largest circle " << largest;
    return out.str();
  }
  return "";
}

}  // namespace fpo::gen
