// SPDX-License-Identifier: GPL-3.0-or-later
// The one translation unit of the tiled engine that includes CGAL (plain
// Delaunay triangulation, EPICK: exact predicates, inexact constructions).
#include "optimizer/tiled_optimizer.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_face_base_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <array>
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
#include "torus/spatial_order.h"
#include "triangulation/torus_triangulation.h"

namespace fpo::gen {
namespace {

// Which copy of a point a vertex is: the point's index and its offset
// (dx, dy) in {-1, 0, 1}^2, coded as 3 * (dx + 1) + (dy + 1); 4 is the
// original in [0,1)^2.
struct CopyInfo {
  std::uint32_t point = 0;
  std::uint8_t copy = 0;
};
constexpr int kCopies = 9;
constexpr int kOriginal = 4;
constexpr int copy_dx(int code) { return code / 3 - 1; }
constexpr int copy_dy(int code) { return code % 3 - 1; }

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<CopyInfo, Kernel>;
using FaceBase = StampedFaceBase<Kernel, CGAL::Triangulation_face_base_2<Kernel>>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Triangulation = CGAL::Delaunay_triangulation_2<Kernel, Tds>;
using Vertex_handle = Triangulation::Vertex_handle;
using Face_handle = Triangulation::Face_handle;
using CgalPoint = Kernel::Point_2;

// The margin (kTiledMarginSlack, kTiledGrowFactor: tiled_optimizer.h) is
// shrunk between passes once it exceeds its need by this factor.
constexpr double kShrinkFactor = 1.6;

// A circle's centre counts as inside the unit square up to this much
// outside it: a circle seen twice (two copies of one torus face) is
// harmless, one seen never would be a missed move.
constexpr double kCentreTolerance = 1e-12;

struct Circle {
  Point2 center;  // not wrapped
  double radius2 = 0;
};

// The circle queue holds the candidate circles (centred in the unit square,
// inside the margin).
using QueueEntry = CircleEntry<Face_handle>;

inline Point2 to_point(const CgalPoint& p) { return {p.x(), p.y()}; }

inline Circle circumcircle(const Point2& a, const Point2& b, const Point2& c) {
  // Relative to a, to keep the cancellation small.
  const double bx = b.x - a.x, by = b.y - a.y;
  const double cx = c.x - a.x, cy = c.y - a.y;
  const double d = 2 * (bx * cy - by * cx);
  const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  const double ux = (cy * b2 - by * c2) / d;
  const double uy = (bx * c2 - cx * b2) / d;
  return {{a.x + ux, a.y + uy}, ux * ux + uy * uy};
}

inline double squared_distance(const Point2& a, const Point2& b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}

// A 2x16-bit Morton key of a position in [lo, hi)^2: inserting in this
// order keeps each locate walk short.
std::uint32_t morton_key(const Point2& p, double lo, double hi) {
  const double scale = 65535.0 / (hi - lo);
  const auto qx = static_cast<std::uint32_t>(std::clamp((p.x - lo) * scale, 0.0, 65535.0));
  const auto qy = static_cast<std::uint32_t>(std::clamp((p.y - lo) * scale, 0.0, 65535.0));
  return morton_code(qx, qy);
}

Point2 copy_position(const Point2& p, int code) { return {p.x + copy_dx(code), p.y + copy_dy(code)}; }
bool in_box(const Point2& q, double margin) {
  return q.x >= -margin && q.x < 1 + margin && q.y >= -margin && q.y < 1 + margin;
}

// Inserts into `t` the copies of points[i], i in `which`, that fall into
// [-margin, 1 + margin)^2, in Morton order over that box (short locate
// walks), and calls on_vertex(vertex, i, copy code) for each.
template <class OnVertex>
void insert_copies_in_box(Triangulation& t, const PointList& points, const std::vector<std::uint32_t>& which,
                          double margin, OnVertex on_vertex) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> order;  // (key, point * 9 + copy)
  for (const std::uint32_t i : which)
    for (int code = 0; code < kCopies; ++code) {
      const Point2 q = copy_position(points[i], code);
      if (in_box(q, margin))
        order.push_back({morton_key(q, -margin, 1 + margin), i * kCopies + static_cast<std::uint32_t>(code)});
    }
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  Face_handle hint;
  for (const auto& entry : order) {
    const std::uint32_t i = entry.second / kCopies;
    const int code = static_cast<int>(entry.second % kCopies);
    const Point2 q = copy_position(points[i], code);
    const Vertex_handle v = t.insert(CgalPoint(q.x, q.y), hint);
    on_vertex(v, i, code);
    hint = v->face();
  }
}

// The torus faces of a triangulation of the points' copies
// (TiledFarthestPointOptimizer::export_faces).
bool export_torus_faces(const Triangulation& t, std::size_t n, std::vector<TorusFace>& faces) {
  // Each torus face once: the plane's copy whose corner of the smallest
  // point index is that point's original. Every face touching an original
  // lies within the margin's exact part when m >= 2R (its circle is at most
  // the largest, R), so these are the torus's Delaunay faces.
  faces.clear();
  faces.reserve(2 * n);
  for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f) {
    const CopyInfo c[3] = {f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
    int first = 0;
    if (c[1].point < c[first].point) first = 1;
    if (c[2].point < c[first].point) first = 2;
    if (c[first].copy != kOriginal) continue;
    TorusFace face{};
    for (int i = 0; i < 3; ++i) {
      face.vertex[i] = c[i].point;
      face.offset[i] = {static_cast<std::int8_t>(copy_dx(c[i].copy)), static_cast<std::int8_t>(copy_dy(c[i].copy))};
    }
    // Two copies of one point in a face: not a triangulation the flat one takes.
    if (face.vertex[0] == face.vertex[1] || face.vertex[1] == face.vertex[2] || face.vertex[2] == face.vertex[0]) {
      faces.clear();
      return false;
    }
    faces.push_back(face);
  }
  if (faces.size() != 2 * n) {
    faces.clear();
    return false;
  }
  return true;
}

}  // namespace

double full_grid_radius_bound(const PointList& points) {
  const auto n = points.size();
  std::vector<std::uint8_t> held;
  for (auto k = static_cast<std::size_t>(std::sqrt(static_cast<double>(n))); k >= 2; --k) {
    held.assign(k * k, 0);
    std::size_t filled = 0;
    for (const Point2& p : points) {
      const auto cx = std::min(k - 1, static_cast<std::size_t>(p.x * static_cast<double>(k)));
      const auto cy = std::min(k - 1, static_cast<std::size_t>(p.y * static_cast<double>(k)));
      std::uint8_t& cell = held[cy * k + cx];
      filled += cell == 0 ? 1 : 0;
      cell = 1;
    }
    // A cell's rounding at its edges moves the bound by far less than this slack.
    if (filled == k * k) return std::sqrt(2.0) / static_cast<double>(k) * (1 + 1e-9);
  }
  return 1;
}

namespace {

// The block bound on a k x k grid of about kBlockCellsPerPoint cells a
// point: (J + 2) h / sqrt(2), h = 1/k, J the side of the largest square block
// of empty cells on the torus (wrapping). An empty open disk of radius r
// holds the open square of side s = r sqrt(2) around its centre, and an open
// interval of length s holds at least floor(s / h) - 1 whole half-open cells
// along each axis: a block of j = floor(s / h) - 1 empty cells. So j <= J,
// and r < (J + 2) h / sqrt(2). Blocks up to kBlockMaxSide cells are
// searched (one row of a largest-empty-square DP over the grid extended by
// that many wrapped rows and columns); a larger one gives 1.
constexpr double kBlockCellsPerPoint = 4;
constexpr std::size_t kBlockMaxSide = 64;

double empty_block_radius_bound(const PointList& points) {
  const auto n = points.size();
  const auto k = std::max<std::size_t>(
      2, static_cast<std::size_t>(std::ceil(std::sqrt(kBlockCellsPerPoint * static_cast<double>(n)))));
  std::vector<std::uint8_t> held(k * k, 0);
  for (const Point2& p : points) {
    const auto cx = std::min(k - 1, static_cast<std::size_t>(p.x * static_cast<double>(k)));
    const auto cy = std::min(k - 1, static_cast<std::size_t>(p.y * static_cast<double>(k)));
    held[cy * k + cx] = 1;
  }
  // Every block of side <= kBlockMaxSide (and < k) starts at a cell of the
  // grid and ends within the extension: the DP of the largest empty square
  // ending at each cell finds it.
  const std::size_t side_cap = std::min(kBlockMaxSide, k - 1);
  const std::size_t width = k + side_cap;
  std::vector<std::uint32_t> above(width, 0), row(width, 0);
  std::uint32_t largest = 0;
  for (std::size_t y = 0; y < width; ++y) {
    for (std::size_t x = 0; x < width; ++x) {
      if (held[(y % k) * k + x % k]) {
        row[x] = 0;
        continue;
      }
      const std::uint32_t v = x == 0 || y == 0 ? 1 : 1 + std::min({above[x], row[x - 1], above[x - 1]});
      row[x] = v;
      largest = std::max(largest, v);
    }
    std::swap(above, row);
  }
  if (largest >= side_cap) return 1;
  return (largest + 2) / (std::sqrt(2.0) * static_cast<double>(k));
}

}  // namespace

double empty_circle_radius_bound(const PointList& points) {
  // The full-grid bound only where the block bound gives nothing (it costs
  // O(n) per grid tried). A cell's rounding at its edges moves the bound by
  // far less than the slack.
  const double bound = empty_block_radius_bound(points);
  return bound < 1 ? bound * (1 + 1e-9) : full_grid_radius_bound(points);
}

struct TiledFarthestPointOptimizer::Impl {
  Triangulation triangulation;
  PointList points;
  std::vector<std::array<Vertex_handle, kCopies>> copies;  // point -> its copies (null: outside the margin)
  double margin = 1;
  // The largest empty circle's radius (exact up to rounding); the margin
  // stays >= 2 * kTiledMarginSlack * radius_bound, or 1, which holds every copy.
  double radius_bound = 1;
  CircleQueue<Face_handle> queue;
  std::uint64_t next_stamp = 1;
  TiledCounters counters;
  std::uint64_t stale_pops = 0;

  // Scratch for one removal: the faces around the hole, then the hole's faces.
  std::vector<HoleBoundaryEdge<Face_handle>> boundary;
  std::vector<Face_handle> hole;

  explicit Impl(const PointList& start, double start_margin = 1);

  bool in_margin(const Point2& q) const { return in_box(q, margin); }

  Circle face_circle(Face_handle f) const {
    return circumcircle(to_point(f->vertex(0)->point()), to_point(f->vertex(1)->point()),
                        to_point(f->vertex(2)->point()));
  }
  // A circle is a candidate (a true empty circle of the torus, seen once or,
  // at the square's edge, twice) if centred in the unit square with a radius
  // inside the margin.
  bool is_candidate(const Circle& c) const {
    const double lo = -kCentreTolerance, hi = 1 + kCentreTolerance;
    return c.radius2 <= margin * margin && c.center.x >= lo && c.center.x < hi && c.center.y >= lo && c.center.y < hi;
  }

  // ---- The circle queue (candidate faces) ----
  bool is_live(const QueueEntry& c) const {
    return triangulation.tds().faces().is_used(c.face) && c.face->stamp == c.stamp;
  }
  void stamp_and_queue(Face_handle f);
  void rebuild_queue();
  // The largest candidate circle; radius^2 -1 if there is none.
  const QueueEntry* largest_circle();

  void build(const std::vector<std::uint32_t>& which, double new_margin);
  void build_all(double new_margin) {
    std::vector<std::uint32_t> all(points.size());
    std::iota(all.begin(), all.end(), 0u);
    build(all, new_margin);
  }
  void insert_copies(std::uint32_t index, const Point2& p, Face_handle hint);
  void remove_copies(std::uint32_t index);
  void remove_vertex(Vertex_handle v);
  double squared_mindist(std::uint32_t index) const;
  void update_bound_and_margin(bool allow_shrink);
  MoveReport move(std::uint32_t index);
};

TiledFarthestPointOptimizer::Impl::Impl(const PointList& start, double start_margin)
    : points(start), copies(start.size()) {
  if (start.size() < 2) throw std::invalid_argument("FPO needs at least 2 points");
  if (start.size() > (1u << 20)) throw std::invalid_argument("too many points for the tiled engine");
  for (const Point2& p : start)
    if (!(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1)) throw std::invalid_argument("start points must lie in [0,1)^2");

  // Repeated positions: every point after the first at a position waits
  // and is then placed at the farthest point, so no point is lost.
  std::vector<std::uint32_t> by_position(start.size());
  std::iota(by_position.begin(), by_position.end(), 0u);
  std::stable_sort(by_position.begin(), by_position.end(), [&](std::uint32_t a, std::uint32_t b) {
    return start[a].x != start[b].x ? start[a].x < start[b].x : start[a].y < start[b].y;
  });
  std::vector<bool> repeat(start.size(), false);
  for (std::size_t k = 1; k < by_position.size(); ++k)
    if (start[by_position[k]] == start[by_position[k - 1]]) repeat[by_position[k]] = true;

  // With every copy present (margin 1) each circle centred in the square is
  // a true empty circle of the torus (radii are below sqrt(2)/2 < 1). A
  // smaller margin >= the largest circle's radius shows that circle (and
  // update_bound_and_margin grows the margin if it is below twice that).
  std::vector<std::uint32_t> placed;
  for (std::uint32_t i = 0; i < start.size(); ++i)
    if (!repeat[i]) placed.push_back(i);
  if (!(start_margin > 0)) throw std::invalid_argument("the tiled engine's margin must be positive");
  if (start_margin < 1 && placed.size() != start.size())
    throw std::invalid_argument("a tiled start with a margin below 1 must have distinct points");
  build(placed, start_margin);
  for (std::uint32_t i = 0; i < start.size(); ++i) {
    if (!repeat[i]) continue;
    const QueueEntry* best = largest_circle();
    const Circle circle = face_circle(best->face);
    insert_copies(i, {wrap01(circle.center.x), wrap01(circle.center.y)}, best->face);
    ++counters.start_duplicates;
  }
  update_bound_and_margin(start_margin >= 1);
}

void TiledFarthestPointOptimizer::Impl::stamp_and_queue(Face_handle f) {
  f->stamp = next_stamp++;
  if (triangulation.is_infinite(f)) return;
  const Circle c = face_circle(f);
  if (!is_candidate(c)) return;
  queue.push(c.radius2, f->stamp, f);
}

void TiledFarthestPointOptimizer::Impl::rebuild_queue() {
  queue.clear();
  for (auto f = triangulation.all_faces_begin(); f != triangulation.all_faces_end(); ++f) {
    f->stamp = next_stamp++;
    if (triangulation.is_infinite(f)) continue;
    const Circle c = face_circle(f);
    if (is_candidate(c)) queue.add(c.radius2, f->stamp, f);
  }
  queue.heapify();
}

const QueueEntry* TiledFarthestPointOptimizer::Impl::largest_circle() {
  return queue.top([&](const QueueEntry& c) { return is_live(c); }, stale_pops, triangulation.tds().number_of_faces());
}

void TiledFarthestPointOptimizer::Impl::build(const std::vector<std::uint32_t>& which, double new_margin) {
  ++counters.rebuilds;
  margin = std::min(1.0, new_margin);
  triangulation.clear();
  for (auto& slots : copies) slots.fill(Vertex_handle());
  insert_copies_in_box(triangulation, points, which, margin, [&](Vertex_handle v, std::uint32_t i, int code) {
    v->info() = {i, static_cast<std::uint8_t>(code)};
    copies[i][static_cast<std::size_t>(code)] = v;
  });
  rebuild_queue();
}

void TiledFarthestPointOptimizer::Impl::insert_copies(std::uint32_t index, const Point2& p, Face_handle hint) {
  points[index] = p;
  // The original first (its hint is the face of the circle it fills), then
  // each copy from the last one inserted.
  for (int step = 0; step < kCopies; ++step) {
    const int code = (kOriginal + step) % kCopies;
    const Point2 q = copy_position(p, code);
    if (!in_margin(q)) continue;
    const auto before = triangulation.number_of_vertices();
    const Vertex_handle v = triangulation.insert(CgalPoint(q.x, q.y), hint);
    // An empty circle's centre never holds a point; a duplicate here is a bug.
    if (triangulation.number_of_vertices() == before)
      throw std::logic_error("FPO (tiled) insertion hit an existing point");
    v->info() = {index, static_cast<std::uint8_t>(code)};
    copies[index][static_cast<std::size_t>(code)] = v;
    // Every face the insertion created or changed is incident to v.
    auto face = triangulation.incident_faces(v), done = face;
    do stamp_and_queue(face);
    while (++face != done);
    hint = v->face();
  }
}

void TiledFarthestPointOptimizer::Impl::remove_vertex(Vertex_handle v) {
  // The faces across the star's link edges survive the removal; a flood
  // from them, never crossing back out, finds exactly the faces that fill
  // the hole, including those remove() recycles in place.
  boundary.clear();
  auto face = triangulation.incident_faces(v), done = face;
  do {
    const int i = face->index(v);
    boundary.push_back(boundary_edge(Face_handle(face), i));
  } while (++face != done);
  triangulation.remove(v);
  flood_hole(boundary, hole);
  for (const Face_handle f : hole) stamp_and_queue(f);
}

void TiledFarthestPointOptimizer::Impl::remove_copies(std::uint32_t index) {
  for (Vertex_handle& v : copies[index]) {
    if (v == Vertex_handle()) continue;
    remove_vertex(v);
    v = Vertex_handle();
  }
}

double TiledFarthestPointOptimizer::Impl::squared_mindist(std::uint32_t index) const {
  const Vertex_handle v = copies[index][kOriginal];
  const Point2 p = points[index];
  double best = std::numeric_limits<double>::infinity();
  auto neighbour = triangulation.incident_vertices(v), done = neighbour;
  do {
    if (!triangulation.is_infinite(neighbour)) best = std::min(best, squared_distance(p, to_point(neighbour->point())));
  } while (++neighbour != done);
  return best;
}

void TiledFarthestPointOptimizer::Impl::update_bound_and_margin(bool allow_shrink) {
  const QueueEntry* top = largest_circle();
  radius_bound = top ? std::sqrt(top->radius2) : 0;
  const double needed = 2 * kTiledMarginSlack * radius_bound;
  if (margin < 1 && needed > margin) {
    build_all(needed * kTiledGrowFactor);
  } else if (allow_shrink && needed * kShrinkFactor < margin) {
    build_all(needed);
  }
}

MoveReport TiledFarthestPointOptimizer::Impl::move(std::uint32_t index) {
  // The paper's step for one point (the flat engine's move_point() has the
  // same map, with its bookkeeping):
  //  1. Read the point's mindist off its star; remove it and its copies
  //     (remove_copies: the faces filling each hole are queued).
  //  2. The largest empty circle: the queue's top (the search is always global).
  //  3. Re-insert at that circle's centre if it gains (move_rule.h), else put
  //     the point back where it was.
  //  4. Keep the margin above twice the largest circle (rebuild if not).
  ++counters.moves_tried;
  MoveReport report;
  const double before2 = squared_mindist(index);
  report.mindist_before = std::sqrt(before2);
  const Point2 old_position = points[index];
  remove_copies(index);

  // The margin is >= 2 * (the largest circle before the removal), and no
  // circle after it is larger than that: the queue holds every circle.
  const QueueEntry* best = largest_circle();
  const double best2 = best ? best->radius2 : -1;
  const bool improves = move_gains(best2, before2);
  const Face_handle face = best ? best->face : triangulation.finite_faces_begin();
  if (improves) {
    const Circle circle = face_circle(face);
    insert_copies(index, {wrap01(circle.center.x), wrap01(circle.center.y)}, face);
    ++counters.moves_made;
  } else {
    insert_copies(index, old_position, face);
  }
  update_bound_and_margin(false);
  report.moved = improves;
  report.mindist_after = improves ? std::sqrt(best2) : report.mindist_before;
  return report;
}

// ---- Public interface ----

TiledFarthestPointOptimizer::TiledFarthestPointOptimizer(const PointList& start)
    : impl_(std::make_unique<Impl>(start)) {}
TiledFarthestPointOptimizer::TiledFarthestPointOptimizer(const PointList& start, double margin)
    : impl_(std::make_unique<Impl>(start, margin)) {}
TiledFarthestPointOptimizer::~TiledFarthestPointOptimizer() = default;

std::size_t TiledFarthestPointOptimizer::run_pass() {
  std::size_t moved = 0;
  const auto n = static_cast<std::uint32_t>(impl_->points.size());
  for (std::uint32_t i = 0; i < n; ++i) moved += impl_->move(i).moved ? 1 : 0;
  impl_->update_bound_and_margin(true);
  return moved;
}

std::size_t TiledFarthestPointOptimizer::run_pass(const std::vector<std::uint32_t>& order) {
  std::size_t moved = 0;
  for (const std::uint32_t i : order) {
    if (i >= impl_->points.size()) throw std::out_of_range("point index out of range");
    moved += impl_->move(i).moved ? 1 : 0;
  }
  impl_->update_bound_and_margin(true);
  return moved;
}

void TiledFarthestPointOptimizer::end_pass() { impl_->update_bound_and_margin(true); }

MoveReport TiledFarthestPointOptimizer::move_point(std::uint32_t index) {
  if (index >= impl_->points.size()) throw std::out_of_range("point index out of range");
  return impl_->move(index);
}

std::size_t TiledFarthestPointOptimizer::size() const { return impl_->points.size(); }
const PointList& TiledFarthestPointOptimizer::points() const { return impl_->points; }
const TiledCounters& TiledFarthestPointOptimizer::counters() const { return impl_->counters; }
double TiledFarthestPointOptimizer::margin() const { return impl_->margin; }
double TiledFarthestPointOptimizer::largest_circle_radius() const { return impl_->radius_bound; }

bool TiledFarthestPointOptimizer::export_faces(std::vector<TorusFace>& faces) const {
  return export_torus_faces(impl_->triangulation, impl_->points.size(), faces);
}

bool plain_torus_faces(const PointList& points, double margin, std::vector<TorusFace>& faces) {
  faces.clear();
  if (points.size() < 2 || !(margin > 0 && margin < 1)) return false;
  for (const Point2& p : points)
    if (!(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1)) return false;
  Triangulation t;
  std::vector<std::uint32_t> all(points.size());
  std::iota(all.begin(), all.end(), 0u);
  std::size_t inserted = 0;
  insert_copies_in_box(t, points, all, margin, [&](Vertex_handle v, std::uint32_t i, int code) {
    v->info() = {i, static_cast<std::uint8_t>(code)};
    ++inserted;
  });
  // A repeated position is one vertex for several copies.
  if (t.number_of_vertices() != inserted) return false;
  return export_torus_faces(t, points.size(), faces);
}

EdgeMindists TiledFarthestPointOptimizer::edge_mindists() const {
  std::vector<double> local2(impl_->points.size());
  for (std::uint32_t i = 0; i < local2.size(); ++i) local2[i] = impl_->squared_mindist(i);
  return EdgeMindists::from_squared(local2);
}

std::string TiledFarthestPointOptimizer::check_invariants() const {
  const Impl& m = *impl_;
  std::ostringstream failure;
  if (!m.triangulation.is_valid()) return "the triangulation is not valid";
  std::size_t expected_vertices = 0;
  for (std::uint32_t i = 0; i < m.points.size(); ++i) {
    const Point2& p = m.points[i];
    if (!(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1)) {
      failure << "point " << i << " lies outside [0,1)^2";
      return failure.str();
    }
    for (int code = 0; code < kCopies; ++code) {
      const Point2 q = copy_position(p, code);
      const Vertex_handle v = m.copies[i][static_cast<std::size_t>(code)];
      const bool inside = m.in_margin(q);
      if (inside != (v != Vertex_handle())) {
        failure << "copy " << code << " of point " << i << (inside ? " is missing" : " lies outside the margin");
        return failure.str();
      }
      if (!inside) continue;
      ++expected_vertices;
      if (v->info().point != i || v->info().copy != code || v->point().x() != q.x || v->point().y() != q.y) {
        failure << "copy " << code << " of point " << i << " is not the vertex recorded for it";
        return failure.str();
      }
    }
  }
  if (m.triangulation.number_of_vertices() != expected_vertices) {
    failure << "the triangulation has " << m.triangulation.number_of_vertices() << " vertices, expected "
            << expected_vertices;
    return failure.str();
  }
  // The largest candidate by a scan, the queue's top live entry, the bound
  // and the margin must agree.
  double largest2 = 0;
  for (auto f = m.triangulation.finite_faces_begin(); f != m.triangulation.finite_faces_end(); ++f) {
    const Circle c = m.face_circle(f);
    if (m.is_candidate(c)) largest2 = std::max(largest2, c.radius2);
  }
  double top2 = 0;
  for (const QueueEntry& c : m.queue.entries())
    if (m.is_live(c)) top2 = std::max(top2, c.radius2);
  if (top2 != largest2) {
    failure << "queue top radius^2 " << top2 << " differs from the largest circle " << largest2;
    return failure.str();
  }
  const double largest = std::sqrt(largest2);
  if (m.margin < 1 && m.margin < 2 * largest) {
    failure << "margin " << m.margin << " is below twice the largest circle " << largest;
    return failure.str();
  }
  for (std::uint32_t i = 0; i < m.points.size(); ++i) {
    double brute = std::numeric_limits<double>::infinity();
    for (std::uint32_t j = 0; j < m.points.size(); ++j)
      if (j != i) brute = std::min(brute, torus_distance2(m.points[i], m.points[j]));
    const double seen = m.squared_mindist(i);
    if (std::fabs(seen - brute) > 1e-12 * brute) {
      failure << "point " << i << ": mindist^2 " << seen << " from the triangulation, " << brute << " by brute force";
      return failure.str();
    }
  }
  return "";
}

}  // namespace fpo::gen
