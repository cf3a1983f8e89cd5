// SPDX-License-Identifier: GPL-3.0-or-later
// A periodic Delaunay triangulation of the unit torus on flat arrays, made
// for farthest-point optimization's two operations: remove a vertex and
// retriangulate its hole; insert a point into a known conflicting face.
//
// Faces are triples of corners: a vertex (a point index) and that vertex's
// integer translation in the face's frame, so each face is one planar
// counterclockwise triangle; faces are normalized to the smallest offsets 0.
// Adjacency is stored per half-edge: adj[3f+i] = 3g+j names the neighbour g
// across the edge opposite corner i of f and its edge j. No per-element
// allocation: removed faces go to a free list and are reused.
//
// Valid in CGAL's 1-sheeted covering condition: every edge squared shorter
// than kOneSheetEdge2 (0.166 on the unit torus). Then the triangulation is a
// simplicial complex on the torus, every conflict region and hole is a disc,
// and no vertex meets itself. Operations plan first and commit only if the
// result keeps the condition; otherwise they return false and change nothing.
//
// A second condition serves small n (optimizer/small_n_engine.h), where
// well-spread sets have edges beyond the covering criterion: every empty
// circle's radius below 1/4 before a removal (Validity::SmallCircles; the
// caller checks it, FlatOptimizer does). Then a vertex's star and the faces
// around it lie within 1/2 of it, so they and their periodic copies are
// disjoint, and every circle after the removal has radius below 1/2 (a new
// circle of radius r holds the removed point, and the half of it away from
// that point, radius r/2, was empty before), so no circle holds two copies of
// one point: every operation is the plane's, once per copy. An insertion
// checks the rest as it floods (a face reached in two copies refuses it).
//
// All decisions use exact predicates (torus_predicates.h). Points that are
// exactly cocircular are resolved without symbolic perturbation (a point on a
// circle is not in conflict), so such ties may triangulate differently from
// CGAL, which perturbs symbolically.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "torus/point.h"
#include "triangulation/torus_geometry.h"
#include "triangulation/torus_predicates.h"

namespace fpo::gen {

// One face as a triangulation hands it over: corners counterclockwise.
struct TorusFace {
  std::uint32_t vertex[3];
  TorusOffset offset[3];
};

class TorusTriangulation {
 public:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  // Which validity condition the operations keep (see above).
  enum class Validity {
    OneSheet,      // CGAL's 1-sheeted covering: every new edge^2 <= kOneSheetEdge2
    SmallCircles,  // the caller keeps every circle's radius below 1/4 before a removal
  };

  // Takes a complete periodic triangulation (every vertex of `points` used,
  // every edge shared by exactly two faces). Throws std::invalid_argument
  // when the faces do not form one.
  TorusTriangulation(const PointList& points, const std::vector<TorusFace>& faces,
                     Validity validity = Validity::OneSheet);
  Validity validity() const { return validity_; }

  std::size_t number_of_vertices() const { return points_.size(); }
  std::size_t face_capacity() const { return vertex_.size() / 3; }
  bool face_alive(std::uint32_t f) const { return vertex_[3 * f] != kNone; }
  bool vertex_alive(std::uint32_t v) const { return corner_of_[v] != kNone; }
  const PointList& points() const { return points_; }

  std::uint32_t vertex(std::uint32_t f, int i) const { return vertex_[3 * f + i]; }
  TorusOffset offset(std::uint32_t f, int i) const { return offset_[3 * f + i]; }
  TorusCorner corner(std::uint32_t f, int i) const {
    const std::uint32_t v = vertex_[3 * f + i];
    const TorusOffset o = offset_[3 * f + i];
    return {points_[v], o.x, o.y, v};
  }
  TorusCircle circle(std::uint32_t f) const { return torus_circumcircle(corner(f, 0), corner(f, 1), corner(f, 2)); }

  // What the removal of v reads off its star first (plan_removal): the
  // squared distance from v to its nearest neighbour (a Delaunay neighbour),
  // and CGAL's test before it removes v (remove_degree_init in
  // Periodic_2_triangulation_2): whether the bounding box of v and its
  // translated neighbours has a diagonal longer than the covering criterion.
  // CGAL then removes v in its 9-sheeted covering, where FPO's hole search
  // turns global; the flat optimizer copies that rule to make the same moves.
  struct StarGeometry {
    double mindist2 = 0;
    bool star_too_big = false;
  };

  // Inserts point index v (not a vertex now) at position p in [0,1)^2, whose
  // copy p + po in the frame of face f lies strictly inside f's circle. The
  // faces created (all incident to v) go to `star`. Returns false (and changes
  // nothing) if a new edge would leave the 1-sheeted covering (OneSheet), or
  // the conflict region meets itself in two periodic copies. If p lies only
  // on f's circle (cocircular points), it starts from the face holding p.
  bool insert(std::uint32_t v, const Point2& p, std::uint32_t f, TorusOffset po, std::vector<std::uint32_t>& star) {
    return insert(v, p, f, po, star, own_, nullptr);
  }

  // ---- Zones: moves on several threads at once ----
  // A zone is a set of faces that one thread owns for a while: the caller
  // labels every face (zone_of[f]) with faces whose vertices are all points
  // that only this zone's moves move. With a Zone, a removal and insert()
  // read and write only faces of zone `own`, their vertices and the caller's
  // Workspace, and refuse (false, nothing changed) a move that would reach
  // any other face, or (removal) a star too big for the 1-sheeted covering's
  // removal (the optimizer's search would be global). So operations on
  // different zones touch disjoint data and may run at once, and each zone's
  // result does not depend on the others'. A removal frees two faces and an
  // insertion needs two: a zone's moves reuse their own faces and never grow
  // the arrays (each move must insert its point again before the next).
  // The labels must not change while zone operations run.
  struct Zone {
    const std::uint32_t* zone_of = nullptr;  // face_capacity() labels
    std::uint32_t own = 0;
  };

  // Scratch of one caller's operations (kept to avoid allocation), its
  // conflict-flood epochs (a lane of its own, so no two workspaces' marks
  // meet) and the faces its removals freed.
  class Workspace {
   private:
    friend class TorusTriangulation;
    struct LinkVertex {
      std::uint32_t v;
      TorusOffset o;        // in the removed vertex's frame
      std::uint32_t outer;  // half-edge across the polygon edge from here to the next vertex
    };
    struct Ear {
      int prev, mid, next;
    };
    struct Conflict {
      std::uint32_t f;
      TorusOffset po;  // the point's offset in f's frame
    };
    struct FloodStep {
      std::uint32_t f;
      TorusOffset po;     // the point's offset in f's frame
      std::uint8_t edge;  // f's next edge to cross
      std::uint8_t left;  // edges of f still to cross
    };
    struct BoundaryEdge {
      std::uint32_t a, b;
      TorusOffset oa, ob, op;  // in the frame of the conflict face it came from
      std::uint32_t outer;     // half-edge outside the conflict region
    };
    std::vector<LinkVertex> link;
    std::vector<Point2> link_points;  // link[k]'s point
    std::vector<std::uint32_t> star_faces;
    std::vector<Ear> ears;
    std::vector<int> next_in_polygon;
    std::vector<Conflict> conflicts;
    std::vector<FloodStep> flood;
    std::vector<BoundaryEdge> boundary;
    std::vector<std::uint32_t> free;  // free face indices
    std::uint64_t lane = 0;
    std::uint64_t epoch = 0;
  };
  static constexpr std::uint32_t kEpochLanes = 64;
  // A workspace with a lane of its own; at most kEpochLanes - 1 per triangulation.
  Workspace make_workspace();
  // The workspace of the serial operations.
  Workspace& own_workspace() { return own_; }

  // ---- Removing a vertex, or moving it within its star ----
  // Late in a run most moves leave a point's neighbours as they were, so a
  // removal comes in two steps. plan_removal() reads v's StarGeometry and
  // finds the Delaunay faces of v's hole into the workspace, changing
  // nothing; false: the removal is refused (a new edge would leave the
  // 1-sheeted covering (OneSheet), v is its own neighbour, or the zone's
  // conditions). planned_hole_size() / planned_hole_circle(k) give those
  // faces' circles in the hole's order, in v's frame (the same numbers as
  // circle() of the faces the removal makes). Then either move_within_star()
  // moves v to p (its copy p + po in v's frame) if its old neighbours stay
  // its Delaunay neighbours, changing only v's point and its faces' offsets
  // (false: nothing changed), or commit_removal() removes v: the hole's
  // faces go to `hole` in that order, and `v_offset` receives the offset of
  // v's old position in the frame of hole.front() (where re-inserting it
  // restores the star). The workspace must not be used in between.
  bool plan_removal(std::uint32_t v, StarGeometry* geometry, Workspace& workspace, const Zone* zone);
  std::size_t planned_hole_size(const Workspace& workspace) const { return workspace.ears.size(); }
  // The planned star's faces (v's faces now; move_within_star keeps them).
  const std::vector<std::uint32_t>& planned_star_faces(const Workspace& workspace) const {
    return workspace.star_faces;
  }
  TorusCircle planned_hole_circle(const Workspace& workspace, std::size_t k) const;
  bool move_within_star(std::uint32_t v, const Point2& p, TorusOffset po, const Workspace& workspace);
  void commit_removal(std::uint32_t v, std::vector<std::uint32_t>& hole, TorusOffset& v_offset, Workspace& workspace);
  bool insert(std::uint32_t v, const Point2& p, std::uint32_t f, TorusOffset po, std::vector<std::uint32_t>& star,
              Workspace& workspace, const Zone* zone);

  // Checks the structure (adjacency symmetric and consistent in vertices and
  // frames, faces counterclockwise, every vertex's corner right, 2n faces),
  // and that every edge is locally Delaunay (exact). "" when all hold.
  std::string check() const;

  // Every edge once, as (smaller vertex, larger vertex, offset of the larger
  // relative to the smaller), sorted: for comparisons with other triangulations.
  struct Edge {
    std::uint32_t a, b;
    TorusOffset ab;
    friend bool operator<(const Edge& l, const Edge& r) {
      if (l.a != r.a) return l.a < r.a;
      if (l.b != r.b) return l.b < r.b;
      if (l.ab.x != r.ab.x) return l.ab.x < r.ab.x;
      return l.ab.y < r.ab.y;
    }
    friend bool operator==(const Edge& l, const Edge& r) { return l.a == r.a && l.b == r.b && l.ab == r.ab; }
  };
  std::vector<Edge> edges() const;
  static std::vector<Edge> edges_of(const std::vector<TorusFace>& faces);

  // Asks the memory system for vertex v's point and one face of its star
  // ahead of a move of v: a pass visits points in index order, not by
  // position, so without this most of a move at large n waits for memory.
  // Changes nothing.
  void prefetch_star(std::uint32_t v) const {
    __builtin_prefetch(&points_[v]);
    const std::uint32_t c = corner_of_[v];
    if (c == kNone) return;
    __builtin_prefetch(&vertex_[c]);
    __builtin_prefetch(&offset_[c]);
    __builtin_prefetch(&adj_[c]);
  }

 private:
  static int ccw(int i) { return i == 2 ? 0 : i + 1; }
  static int cw(int i) { return i == 0 ? 2 : i - 1; }
  void link(std::uint32_t half_a, std::uint32_t half_b) {
    adj_[half_a] = half_b;
    adj_[half_b] = half_a;
  }
  std::uint32_t new_face(Workspace& workspace, const Zone* zone);
  // Walks from face f (p's offset po in its frame) to the face holding p;
  // false if it would leave the zone.
  bool locate(const Point2& p, std::uint32_t& f, TorusOffset& po, const Zone* zone) const;
  // The operations, compiled once without zone checks (serial) and once with.
  template <bool kZoned>
  bool plan_in(std::uint32_t v, StarGeometry* geometry, Workspace& workspace, const Zone* zone);
  // plan_in's two steps: the walk around v's star (link, mindist, box), then
  // the ear clipping of its link polygon (the hole's faces).
  template <bool kZoned>
  bool walk_star(std::uint32_t v, Workspace& workspace, const Zone* zone, double& mindist2, bool& star_too_big);
  bool clip_ears(Workspace& workspace, bool star_too_big);
  template <bool kZoned>
  bool insert_in(std::uint32_t v, const Point2& p, std::uint32_t f, TorusOffset po, std::vector<std::uint32_t>& star,
                 Workspace& workspace, const Zone* zone);
  // insert_in's two steps: the Bowyer-Watson flood of the faces whose circle
  // holds p (nothing changes; false refuses), then the new star's faces.
  template <bool kZoned>
  bool flood_conflicts(const Point2& p, std::uint32_t f, TorusOffset po, Workspace& workspace, const Zone* zone);
  void commit_insertion(std::uint32_t v, const Point2& p, std::vector<std::uint32_t>& star, Workspace& workspace,
                        const Zone* zone);
  template <bool kZoned>
  static bool outside(const Zone* zone, std::uint32_t f) {
    return kZoned && zone->zone_of[f] != zone->own;
  }
  static bool outside(const Zone* zone, std::uint32_t f) { return zone && outside<true>(zone, f); }
  // Writes face f's corners, normalized (the smallest offset 0 on each axis:
  // one stored copy per triangle, small offsets), and their vertices'
  // corners; returns the offset subtracted. Offsets by reference and in ints:
  // small structs passed in registers cost more to unpack than the work.
  TorusOffset set_face(std::uint32_t f, std::uint32_t v0, std::uint32_t v1, std::uint32_t v2, const TorusOffset& o0,
                       const TorusOffset& o1, const TorusOffset& o2) {
    const int x0 = o0.x, x1 = o1.x, x2 = o2.x, y0 = o0.y, y1 = o1.y, y2 = o2.y;
    const int mx = std::min(x0, std::min(x1, x2)), my = std::min(y0, std::min(y1, y2));
    std::uint32_t* const fv = &vertex_[3 * f];
    TorusOffset* const fo = &offset_[3 * f];
    fv[0] = v0;
    fv[1] = v1;
    fv[2] = v2;
    fo[0].x = static_cast<std::int8_t>(x0 - mx);
    fo[0].y = static_cast<std::int8_t>(y0 - my);
    fo[1].x = static_cast<std::int8_t>(x1 - mx);
    fo[1].y = static_cast<std::int8_t>(y1 - my);
    fo[2].x = static_cast<std::int8_t>(x2 - mx);
    fo[2].y = static_cast<std::int8_t>(y2 - my);
    corner_of_[v0] = 3 * f;
    corner_of_[v1] = 3 * f + 1;
    corner_of_[v2] = 3 * f + 2;
    return {static_cast<std::int8_t>(mx), static_cast<std::int8_t>(my)};
  }
  int side_of_circle(std::uint32_t f, const Point2& p, TorusOffset po) const {
    const std::uint32_t* v = &vertex_[3 * f];
    const TorusOffset* o = &offset_[3 * f];
    return torus_side_of_circle(points_[v[0]], points_[v[1]], points_[v[2]], p, o[0], o[1], o[2], po);
  }

  Validity validity_;
  PointList points_;
  std::vector<std::uint32_t> vertex_;     // 3 per face; kNone for a free face
  std::vector<TorusOffset> offset_;       // 3 per face
  std::vector<std::uint32_t> adj_;        // 3 per face: opposite half-edge
  std::vector<std::uint32_t> corner_of_;  // per vertex: one corner 3f+i, kNone if removed
  std::vector<std::uint64_t> mark_;       // per face: conflict flood epochs
  std::vector<TorusOffset> mark_po_;      // per face: the point's offset in its frame when marked
  std::uint32_t lanes_used_ = 1;          // epoch lanes given to workspaces (0: own_)

  Workspace own_;  // the serial operations' (its free list is the shared one)
};

}  // namespace fpo::gen
