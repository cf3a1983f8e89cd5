// SPDX-License-Identifier: GPL-3.0-or-later
// FPO on CGAL's periodic Delaunay triangulation (torus/cgal_periodic.h).
#include "optimizer/farthest_point_optimizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "optimizer/circle_queue.h"
#include "optimizer/move_rule.h"
#include "optimizer/stamped_faces.h"
#include "torus/cgal_periodic.h"
#include "torus/spatial_order.h"
#include "triangulation/torus_geometry.h"
#include "triangulation/torus_triangulation.h"

namespace fpo::gen {
namespace {

using FaceBase = StampedFaceBase<cgal::Traits, cgal::PlainFaceBase>;
using Triangulation = cgal::PeriodicDelaunay<FaceBase>;
using Vertex_handle = Triangulation::Vertex_handle;
using Face_handle = Triangulation::Face_handle;
using CgalPoint = Triangulation::Point;

// Start points inserted before the Morton-ordered rest (see Impl::Impl).
constexpr std::size_t kSpreadBatch = 128;

// The Morton key of a point of [0,1)^2 on the 2^16 x 2^16 grid.
std::uint32_t morton_key(const Point2& p) {
  return morton_code(static_cast<std::uint32_t>(p.x * 65536.0), static_cast<std::uint32_t>(p.y * 65536.0));
}

using QueueEntry = CircleEntry<Face_handle>;

}  // namespace

struct FarthestPointOptimizer::Impl {
  Triangulation triangulation;
  PointList points;
  std::vector<Vertex_handle> vertex_of;  // point index -> its vertex
  SearchScope scope;
  CircleQueue<Face_handle> queue;  // Global scope only
  std::uint64_t next_stamp = 1;
  OptimizerCounters counters;

  // Scratch for one move: the faces around the hole, then the hole's faces.
  std::vector<HoleBoundaryEdge<Face_handle>> boundary;
  std::vector<Face_handle> hole;

  Impl(const PointList& start, SearchScope search_scope);

  // ---- Face geometry (inline: the hottest code outside CGAL) ----
  // Corners and circles in the canonical form of torus_geometry.h, so the
  // flat triangulation computes the same bits.
  TorusCorner face_corner(Face_handle f, int i) const {
    if (triangulation.is_1_cover()) {
      // Offsets are 0/1 per axis (bit 1: x, bit 0: y) on the unit domain.
      const Vertex_handle v = f->vertex(i);
      const int off = f->offset(i);
      return {{v->point().x(), v->point().y()}, (off >> 1) & 1, off & 1, v->info()};
    }
    const Vertex_handle v = f->vertex(i);
    const auto off = triangulation.get_offset(f, i);
    return {{v->point().x(), v->point().y()}, off.x(), off.y(), triangulation.get_original_vertex(v)->info()};
  }
  TorusCircle face_circle(Face_handle f) const {
    return torus_circumcircle(face_corner(f, 0), face_corner(f, 1), face_corner(f, 2));
  }
  double edge_length2(Face_handle f, int i, int j) const {
    return torus_distance2(face_corner(f, i), face_corner(f, j));
  }

  // ---- The circle queue (Global scope) ----
  bool is_live(const QueueEntry& c) const;
  void stamp_and_queue(Face_handle f);
  void rebuild_queue();
  const QueueEntry& largest_queued_circle();

  // ---- Moves ----
  void refresh_vertex_table();
  double squared_mindist(Vertex_handle v) const;
  double squared_mindist_and_hole_boundary(Vertex_handle v);
  void collect_hole();
  Face_handle largest_face(const std::vector<Face_handle>& faces, double& radius2) const;
  Face_handle largest_face_anywhere(double& radius2) const;
  Vertex_handle insert_point(std::uint32_t index, const Point2& p, Face_handle hint);
  void after_insert(Vertex_handle v, bool was_one_sheet);
  MoveReport move(std::uint32_t index);
};

FarthestPointOptimizer::Impl::Impl(const PointList& start, SearchScope search_scope)
    : points(start), vertex_of(start.size()), scope(search_scope) {
  if (start.size() < 2) throw std::invalid_argument("FPO needs at least 2 points");
  if (start.size() > std::numeric_limits<std::uint32_t>::max() / 2) throw std::invalid_argument("too many points");
  for (const Point2& p : start)
    if (!(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1)) throw std::invalid_argument("start points must lie in [0,1)^2");

  // Insertion order: a first batch in index order spreads over the domain
  // (a random start is uniform), so CGAL leaves its slow 9-sheeted covering
  // early; the rest in Morton order keeps each locate walk short.
  std::vector<std::uint32_t> order(start.size());
  std::iota(order.begin(), order.end(), 0u);
  const auto spread = static_cast<std::ptrdiff_t>(std::min<std::size_t>(start.size(), kSpreadBatch));
  std::stable_sort(order.begin() + spread, order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return morton_key(start[a]) < morton_key(start[b]); });

  std::vector<std::uint32_t> repeats;
  Face_handle hint;
  for (std::uint32_t index : order) {
    const auto before = triangulation.number_of_vertices();
    Vertex_handle v = triangulation.insert(CgalPoint(start[index].x, start[index].y), hint);
    if (triangulation.number_of_vertices() == before) {
      repeats.push_back(index);  // coincides with a point already inserted
    } else {
      v->info() = index;
      vertex_of[index] = v;
    }
    hint = v->face();
  }
  refresh_vertex_table();
  if (scope == SearchScope::Global) rebuild_queue();

  // Place each repeated point at the current farthest point.
  for (std::uint32_t index : repeats) {
    double radius2 = 0;
    const Face_handle best = largest_face_anywhere(radius2);
    const TorusCircle circle = face_circle(best);
    const Point2 target{wrap01(circle.center.x), wrap01(circle.center.y)};
    const bool was_one_sheet = triangulation.is_1_cover();
    after_insert(insert_point(index, target, best), was_one_sheet);
    ++counters.start_duplicates;
  }
}

bool FarthestPointOptimizer::Impl::is_live(const QueueEntry& c) const {
  return triangulation.tds().faces().is_used(c.face) && c.face->stamp == c.stamp;
}

void FarthestPointOptimizer::Impl::stamp_and_queue(Face_handle f) {
  f->stamp = next_stamp++;
  queue.push(face_circle(f).radius2, f->stamp, f);
}

void FarthestPointOptimizer::Impl::rebuild_queue() {
  ++counters.full_rebuilds;
  queue.clear();
  for (auto f = triangulation.faces_begin(); f != triangulation.faces_end(); ++f) {
    f->stamp = next_stamp++;
    queue.add(face_circle(f).radius2, f->stamp, f);
  }
  queue.heapify();
}

const QueueEntry& FarthestPointOptimizer::Impl::largest_queued_circle() {
  // A triangulation always has a live face.
  return *queue.top([&](const QueueEntry& c) { return is_live(c); }, counters.stale_pops,
                    triangulation.tds().number_of_faces());
}

void FarthestPointOptimizer::Impl::refresh_vertex_table() {
  for (auto v = triangulation.unique_vertices_begin(); v != triangulation.unique_vertices_end(); ++v)
    vertex_of[v->info()] = v;
}

double FarthestPointOptimizer::Impl::squared_mindist(Vertex_handle v) const {
  // The nearest neighbour is always a Delaunay neighbour; each neighbour is
  // the ccw vertex of exactly one incident face.
  double best = std::numeric_limits<double>::infinity();
  auto face = triangulation.incident_faces(v), done = face;
  do {
    const int i = face->index(v);
    best = std::min(best, edge_length2(face, i, Triangulation::ccw(i)));
  } while (++face != done);
  return best;
}

double FarthestPointOptimizer::Impl::squared_mindist_and_hole_boundary(Vertex_handle v) {
  // In the 1-sheeted covering the triangulation is a simplicial complex: the
  // face across each link edge survives the removal and borders the hole.
  boundary.clear();
  double best = std::numeric_limits<double>::infinity();
  auto face = triangulation.incident_faces(v), done = face;
  do {
    const int i = face->index(v);
    best = std::min(best, edge_length2(face, i, Triangulation::ccw(i)));
    boundary.push_back(boundary_edge(Face_handle(face), i));
  } while (++face != done);
  return best;
}

void FarthestPointOptimizer::Impl::collect_hole() { flood_hole(boundary, hole); }

Face_handle FarthestPointOptimizer::Impl::largest_face(const std::vector<Face_handle>& faces, double& radius2) const {
  Face_handle best = faces.front();
  radius2 = -1;
  for (const Face_handle f : faces) {
    const double r2 = face_circle(f).radius2;
    if (r2 > radius2) {
      radius2 = r2;
      best = f;
    }
  }
  return best;
}

Face_handle FarthestPointOptimizer::Impl::largest_face_anywhere(double& radius2) const {
  Face_handle best = triangulation.faces_begin();
  radius2 = -1;
  for (auto f = triangulation.faces_begin(); f != triangulation.faces_end(); ++f) {
    const double r2 = face_circle(f).radius2;
    if (r2 > radius2) {
      radius2 = r2;
      best = f;
    }
  }
  return best;
}

Vertex_handle FarthestPointOptimizer::Impl::insert_point(std::uint32_t index, const Point2& p, Face_handle hint) {
  const auto before = triangulation.number_of_vertices();
  Vertex_handle v = triangulation.insert(CgalPoint(p.x, p.y), hint);
  // An empty circle's centre never holds a point; a duplicate here is a bug.
  if (triangulation.number_of_vertices() == before) throw std::logic_error("FPO re-insertion hit an existing point");
  v->info() = index;
  vertex_of[index] = v;
  points[index] = p;
  return v;
}

void FarthestPointOptimizer::Impl::after_insert(Vertex_handle v, bool was_one_sheet) {
  const bool covering_changed = !was_one_sheet || !triangulation.is_1_cover();
  if (covering_changed) refresh_vertex_table();
  if (scope != SearchScope::Global) return;
  if (covering_changed) {
    rebuild_queue();
    return;
  }
  // Every face the insertion created or flipped is incident to the new vertex.
  auto face = triangulation.incident_faces(v), done = face;
  do stamp_and_queue(face);
  while (++face != done);
}

MoveReport FarthestPointOptimizer::Impl::move(std::uint32_t index) {
  // The paper's step for one point (the flat engine's move_point() has the
  // same map):
  //  1. Read the point's mindist off its star (and, in the 1-sheeted
  //     covering, the faces around its hole); remove it.
  //  2. Find the largest empty circle in scope: Global, the queue's top
  //     after queueing the hole's faces; Local, the largest of the hole's
  //     faces. Outside the 1-sheeted covering CGAL gives no hole: the
  //     bookkeeping is rebuilt and the search is global.
  //  3. Re-insert at that circle's centre if it gains (move_rule.h), else put
  //     the point back where it was.
  //  4. Queue the faces the insertion made (Global).
  ++counters.moves_tried;
  MoveReport report;
  Vertex_handle v = vertex_of[index];
  const bool was_one_sheet = triangulation.is_1_cover();
  const double before2 = was_one_sheet ? squared_mindist_and_hole_boundary(v) : squared_mindist(v);
  report.mindist_before = std::sqrt(before2);
  const Point2 old_position = points[index];
  triangulation.remove(v);
  vertex_of[index] = Vertex_handle();

  // Find the farthest point of the scope: the best face and its radius^2.
  hole.clear();
  const bool hole_known = was_one_sheet && triangulation.is_1_cover();
  if (hole_known) {
    collect_hole();
  } else {
    refresh_vertex_table();
    if (scope == SearchScope::Global) rebuild_queue();
  }
  Face_handle best;
  double best_radius2 = 0;
  if (scope == SearchScope::Global) {
    for (const Face_handle f : hole) stamp_and_queue(f);
    const QueueEntry& top = largest_queued_circle();
    best = top.face;
    best_radius2 = top.radius2;
  } else if (hole_known) {
    best = largest_face(hole, best_radius2);
    for (const Face_handle f : hole) f->stamp = 0;  // no queue: clear the flood's sentinel
  } else {
    best = largest_face_anywhere(best_radius2);
  }

  const bool improves = move_gains(best_radius2, before2);
  Point2 target = old_position;
  Face_handle hint = best;
  if (improves) {
    const TorusCircle circle = face_circle(best);
    target = {wrap01(circle.center.x), wrap01(circle.center.y)};
  } else if (!hole.empty()) {
    hint = hole.front();
  }
  const bool one_sheet_before_insert = triangulation.is_1_cover();
  Vertex_handle inserted = insert_point(index, target, hint);
  after_insert(inserted, one_sheet_before_insert);

  report.moved = improves;
  report.mindist_after = improves ? std::sqrt(best_radius2) : report.mindist_before;
  if (improves) ++counters.moves_made;
  return report;
}

// ---- Public interface ----

FarthestPointOptimizer::FarthestPointOptimizer(const PointList& start, SearchScope scope)
    : impl_(std::make_unique<Impl>(start, scope)) {}

FarthestPointOptimizer::~FarthestPointOptimizer() = default;

SearchScope FarthestPointOptimizer::scope() const { return impl_->scope; }

void FarthestPointOptimizer::set_scope(SearchScope scope) {
  if (scope == impl_->scope) return;
  impl_->scope = scope;
  if (scope == SearchScope::Global) {
    impl_->rebuild_queue();
  } else {
    impl_->queue.release();
  }
}

std::size_t FarthestPointOptimizer::run_pass() {
  std::size_t moved = 0;
  const auto n = static_cast<std::uint32_t>(impl_->points.size());
  for (std::uint32_t i = 0; i < n; ++i) moved += impl_->move(i).moved ? 1 : 0;
  return moved;
}

std::size_t FarthestPointOptimizer::run_pass(const std::vector<std::uint32_t>& order) {
  std::size_t moved = 0;
  for (const std::uint32_t i : order) {
    if (i >= impl_->points.size()) throw std::out_of_range("point index out of range");
    moved += impl_->move(i).moved ? 1 : 0;
  }
  return moved;
}

MoveReport FarthestPointOptimizer::move_point(std::uint32_t index) {
  if (index >= impl_->points.size()) throw std::out_of_range("point index out of range");
  return impl_->move(index);
}

std::size_t FarthestPointOptimizer::size() const { return impl_->points.size(); }
const PointList& FarthestPointOptimizer::points() const { return impl_->points; }
const OptimizerCounters& FarthestPointOptimizer::counters() const { return impl_->counters; }

EdgeMindists FarthestPointOptimizer::edge_mindists() const {
  const Impl& m = *impl_;
  std::vector<double> local2(m.points.size(), std::numeric_limits<double>::infinity());
  for (auto f = m.triangulation.faces_begin(); f != m.triangulation.faces_end(); ++f) {
    const TorusCorner c[3] = {m.face_corner(f, 0), m.face_corner(f, 1), m.face_corner(f, 2)};
    for (int i = 0; i < 3; ++i) {
      const int j = Triangulation::ccw(i);
      const double d2 = torus_distance2(c[i], c[j]);
      local2[c[i].id] = std::min(local2[c[i].id], d2);
      local2[c[j].id] = std::min(local2[c[j].id], d2);
    }
  }
  return EdgeMindists::from_squared(local2);
}

bool FarthestPointOptimizer::export_faces(std::vector<TorusFace>& faces) const {
  const Impl& m = *impl_;
  faces.clear();
  if (!m.triangulation.is_1_cover()) return false;
  faces.reserve(m.triangulation.number_of_faces());
  for (auto f = m.triangulation.faces_begin(); f != m.triangulation.faces_end(); ++f) {
    TorusFace face{};
    for (int i = 0; i < 3; ++i) {
      const TorusCorner c = m.face_corner(f, i);
      face.vertex[i] = c.id;
      face.offset[i] = {static_cast<std::int8_t>(c.ox), static_cast<std::int8_t>(c.oy)};
    }
    faces.push_back(face);
  }
  return true;
}

std::string FarthestPointOptimizer::check_invariants() const {
  const Impl& m = *impl_;
  std::ostringstream failure;
  if (!m.triangulation.is_valid()) return "the triangulation is not valid";
  if (m.triangulation.number_of_vertices() != m.points.size()) {
    failure << "the triangulation has " << m.triangulation.number_of_vertices() << " vertices for " << m.points.size()
            << " points";
    return failure.str();
  }
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const Point2& p = m.points[i];
    const Vertex_handle v = m.vertex_of[i];
    if (!(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1)) {
      failure << "point " << i << " lies outside [0,1)^2";
      return failure.str();
    }
    if (v == Vertex_handle() || v->info() != i || v->point().x() != p.x || v->point().y() != p.y) {
      failure << "point " << i << " is not the vertex recorded for it";
      return failure.str();
    }
  }
  if (m.scope != SearchScope::Global) return "";
  double largest = 0;
  for (auto f = m.triangulation.faces_begin(); f != m.triangulation.faces_end(); ++f)
    largest = std::max(largest, m.face_circle(f).radius2);
  // The queue's top live entry must be the largest circle, found by brute force.
  double top = -1;
  for (const QueueEntry& c : m.queue.entries())
    if (m.is_live(c)) top = std::max(top, c.radius2);
  if (top != largest) {
    failure << "queue top radius^2 " << top << " differs from the largest circle " << largest;
    return failure.str();
  }
  return "";
}

}  // namespace fpo::gen
