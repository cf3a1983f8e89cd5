// SPDX-License-Identifier: GPL-3.0-or-later
#include "triangulation/torus_triangulation.h"

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace fpo::gen {
TorusTriangulation::TorusTriangulation(const PointList& points, const std::vector<TorusFace>& faces, Validity validity)
    : validity_(validity), points_(points), corner_of_(points.size(), kNone) {
  const std::size_t n = points.size();
  if (faces.size() != 2 * n) throw std::invalid_argument("a torus triangulation has 2n faces");
  vertex_.resize(3 * faces.size());
  offset_.resize(3 * faces.size());
  adj_.assign(3 * faces.size(), kNone);
  mark_.assign(faces.size(), 0);
  mark_po_.assign(faces.size(), TorusOffset{});
  for (std::uint32_t f = 0; f < faces.size(); ++f) {
    const TorusFace& face = faces[f];
    for (int i = 0; i < 3; ++i)
      if (face.vertex[i] >= n) throw std::invalid_argument("face vertex out of range");
    set_face(f, face.vertex[0], face.vertex[1], face.vertex[2], face.offset[0], face.offset[1], face.offset[2]);
  }
  // Pair each half-edge a->b (b's offset relative to a's) with its twin b->a.
  struct Half {
    std::uint32_t a, b;
    int dx, dy;
    std::uint32_t half;
  };
  auto less = [](const Half& l, const Half& r) {
    if (l.a != r.a) return l.a < r.a;
    if (l.b != r.b) return l.b < r.b;
    if (l.dx != r.dx) return l.dx < r.dx;
    return l.dy < r.dy;
  };
  std::vector<Half> halves;
  halves.reserve(vertex_.size());
  for (std::uint32_t h = 0; h < vertex_.size(); ++h) {
    const std::uint32_t f = h / 3;
    const int i = static_cast<int>(h % 3);
    const std::uint32_t ca = 3 * f + static_cast<std::uint32_t>(ccw(i)), cb = 3 * f + static_cast<std::uint32_t>(cw(i));
    halves.push_back({vertex_[ca], vertex_[cb], offset_[cb].x - offset_[ca].x, offset_[cb].y - offset_[ca].y, h});
  }
  std::sort(halves.begin(), halves.end(), less);
  for (const Half& h : halves) {
    const Half twin{h.b, h.a, -h.dx, -h.dy, 0};
    const auto it = std::lower_bound(halves.begin(), halves.end(), twin, less);
    if (it == halves.end() || less(twin, *it)) throw std::invalid_argument("an edge has no twin");
    if (std::next(it) != halves.end() && !less(twin, *std::next(it)))
      throw std::invalid_argument("an edge is shared by more than two faces");
    adj_[h.half] = it->half;
  }
  for (std::uint32_t v = 0; v < n; ++v)
    if (corner_of_[v] == kNone) throw std::invalid_argument("a point is no vertex");
}

TorusTriangulation::Workspace TorusTriangulation::make_workspace() {
  if (lanes_used_ >= kEpochLanes) throw std::logic_error("too many workspaces for one triangulation");
  Workspace workspace;
  workspace.lane = lanes_used_++;
  return workspace;
}

std::uint32_t TorusTriangulation::new_face(Workspace& workspace, const Zone* zone) {
  if (!workspace.free.empty()) {
    const std::uint32_t f = workspace.free.back();
    workspace.free.pop_back();
    return f;
  }
  if (zone) throw std::logic_error("a zone's insertion found no face its removal freed");
  const auto f = static_cast<std::uint32_t>(vertex_.size() / 3);
  vertex_.insert(vertex_.end(), 3, kNone);
  offset_.insert(offset_.end(), 3, TorusOffset{});
  adj_.insert(adj_.end(), 3, kNone);
  mark_.push_back(0);
  mark_po_.push_back(TorusOffset{});
  return f;
}

bool TorusTriangulation::plan_removal(std::uint32_t v, StarGeometry* geometry, Workspace& ws, const Zone* zone) {
  return zone ? plan_in<true>(v, geometry, ws, zone) : plan_in<false>(v, geometry, ws, nullptr);
}

template <bool kZoned>
bool TorusTriangulation::plan_in(std::uint32_t v, StarGeometry* geometry, Workspace& ws, const Zone* zone) {
  double mindist2 = 0;
  bool star_too_big = false;
  if (!walk_star<kZoned>(v, ws, zone, mindist2, star_too_big)) return false;
  if (geometry) {
    geometry->mindist2 = mindist2;
    geometry->star_too_big = star_too_big;
  }
  return clip_ears(ws, star_too_big);
}

template <bool kZoned>
bool TorusTriangulation::walk_star(std::uint32_t v, Workspace& ws, const Zone* zone, double& mindist2,
                                   bool& star_too_big) {
  // The star, counterclockwise: link vertex k and the polygon edge k -> k+1,
  // in v's frame (v at offset 0). The walk also reads v's StarGeometry.
  ws.star_faces.clear();
  ws.link.clear();
  ws.link_points.clear();
  const Point2 pv = points_[v];
  double best = std::numeric_limits<double>::infinity();
  double xmin = pv.x, xmax = pv.x, ymin = pv.y, ymax = pv.y;
  const std::uint32_t start = corner_of_[v];
  std::uint32_t f = start / 3;
  int i = static_cast<int>(start % 3);
  const std::uint32_t first = f;
  do {
    const std::uint32_t base = 3 * f;
    const int j = ccw(i);
    const std::uint32_t w = vertex_[base + j];
    if (w == v) return false;  // v next to its own copy: nothing changed yet
    // The star's faces and those across its link (their adjacency changes).
    if (outside<kZoned>(zone, f) || outside<kZoned>(zone, adj_[base + i] / 3)) return false;
    const TorusOffset o = offset_[base + j] - offset_[base + i];
    const Point2 pw = points_[w];
    ws.star_faces.push_back(f);
    ws.link.push_back({w, o, adj_[base + i]});
    ws.link_points.push_back(pw);
    const double dx = (pw.x - pv.x) + static_cast<double>(o.x), dy = (pw.y - pv.y) + static_cast<double>(o.y);
    best = std::min(best, dx * dx + dy * dy);
    const double bx = pw.x + static_cast<double>(o.x), by = pw.y + static_cast<double>(o.y);
    xmin = std::min(xmin, bx);
    xmax = std::max(xmax, bx);
    ymin = std::min(ymin, by);
    ymax = std::max(ymax, by);
    const std::uint32_t half = adj_[base + j];
    f = half / 3;
    i = ccw(static_cast<int>(half % 3));
  } while (f != first);
  if (ws.link.size() < 3) throw std::logic_error("a vertex of degree below 3");
  const double box_x = xmax - xmin, box_y = ymax - ymin;
  star_too_big = box_x * box_x + box_y * box_y > kOneSheetEdge2;
  mindist2 = best;
  return !(kZoned && star_too_big);
}

bool TorusTriangulation::clip_ears(Workspace& ws, bool star_too_big) {
  // Ear clipping by empty circles: an ear (prev, mid, next) that turns left
  // and whose circle holds no other polygon vertex strictly inside is a face
  // of the hole's Delaunay triangulation (the polygon is star-shaped from v).
  const int d = static_cast<int>(ws.link.size());
  ws.ears.clear();
  ws.next_in_polygon.resize(static_cast<std::size_t>(d));
  int* const next = ws.next_in_polygon.data();
  const Point2* const P = ws.link_points.data();
  const Workspace::LinkVertex* const L = ws.link.data();
  for (int k = 0; k + 1 < d; ++k) next[k] = k + 1;
  next[d - 1] = 0;
  int remaining = d, prev = d - 1, failures = 0;
  while (remaining > 3) {
    const int mid = next[prev], nx = next[mid];
    bool ear = torus_orientation(P[prev], P[mid], P[nx], L[prev].o, L[mid].o, L[nx].o) > 0;
    if (ear) {
      const TorusCircleTest circle(P[prev], P[mid], P[nx], L[prev].o, L[mid].o, L[nx].o);
      for (int q = next[nx]; ear && q != prev; q = next[q]) ear = circle.side(P[q], L[q].o) <= 0;
    }
    if (ear) {
      // A new edge joins two link vertices, inside the star's box (the same
      // translated coordinates, rounded alike): only a big box can hold a long one.
      if (validity_ == Validity::OneSheet && star_too_big &&
          edge_too_long_for_one_sheet(P[prev], L[prev].o, P[nx], L[nx].o))
        return false;
      ws.ears.push_back({prev, mid, nx});
      next[prev] = nx;
      --remaining;
      failures = 0;
    } else {
      prev = mid;
      if (++failures > remaining) throw std::logic_error("no Delaunay ear in a vertex's hole");
    }
  }
  const int mid = next[prev];
  ws.ears.push_back({prev, mid, next[mid]});
  return true;
}

TorusCircle TorusTriangulation::planned_hole_circle(const Workspace& ws, std::size_t k) const {
  const Workspace::Ear& e = ws.ears[k];
  auto corner = [&](int q) {
    const Workspace::LinkVertex& l = ws.link[static_cast<std::size_t>(q)];
    return TorusCorner{ws.link_points[static_cast<std::size_t>(q)], l.o.x, l.o.y, l.v};
  };
  return torus_circumcircle(corner(e.prev), corner(e.mid), corner(e.next));
}

bool TorusTriangulation::move_within_star(std::uint32_t v, const Point2& p, TorusOffset po, const Workspace& ws) {
  // The planned star (plan_removal), in v's frame: link vertex k at offset
  // L[k].o, the link edge k -> k+1 with the face across it at L[k].outer.
  // With v at p + po, the old faces are the new Delaunay faces if the fan is
  // counterclockwise (p sees every link edge from inside: the same star, a
  // valid triangulation) and every edge of the fan is locally Delaunay: the
  // spokes against the fan's next vertex, the link edges against the far
  // vertex across them. A triangulation whose every edge is locally Delaunay
  // is Delaunay, and it is unique up to exact ties (as remove + insert's).
  const std::size_t d = ws.link.size();
  const Point2* const P = ws.link_points.data();
  const Workspace::LinkVertex* const L = ws.link.data();
  for (std::size_t k = 0; k < d; ++k) {
    const std::size_t k1 = k + 1 == d ? 0 : k + 1, k0 = k == 0 ? d - 1 : k - 1;
    if (torus_orientation(p, P[k], P[k1], po, L[k].o, L[k1].o) <= 0) return false;
    if (validity_ == Validity::OneSheet && edge_too_long_for_one_sheet(p, po, P[k], L[k].o)) return false;
    // The spoke p -> k: the fan's faces (p, k-1, k) and (p, k, k+1).
    if (torus_side_of_circle(p, P[k], P[k1], P[k0], po, L[k].o, L[k1].o, L[k0].o) > 0) return false;
    // The link edge k -> k+1 against the far vertex of the face across it:
    // vertex k sits at corner cw(j) there; its offset there maps the frames.
    const std::uint32_t outer = L[k].outer;
    const std::uint32_t g = outer / 3;
    const int j = static_cast<int>(outer % 3);
    const TorusOffset far = offset_[outer] + (L[k].o - offset_[3 * g + static_cast<std::uint32_t>(cw(j))]);
    if (torus_side_of_circle(p, P[k], P[k1], points_[vertex_[outer]], po, L[k].o, L[k1].o, far) > 0) return false;
  }
  // Commit: v's point; v's offset in its faces moves by po (v's old offset in
  // v's frame is 0), each face normalized again.
  points_[v] = p;
  if (po.x != 0 || po.y != 0) {
    for (const std::uint32_t f : ws.star_faces) {
      const std::uint32_t* fv = &vertex_[3 * f];
      TorusOffset o[3] = {offset_[3 * f], offset_[3 * f + 1], offset_[3 * f + 2]};
      for (int i = 0; i < 3; ++i)
        if (fv[i] == v) o[i] = o[i] + po;
      set_face(f, fv[0], fv[1], fv[2], o[0], o[1], o[2]);
    }
  }
  return true;
}

void TorusTriangulation::commit_removal(std::uint32_t v, std::vector<std::uint32_t>& hole, TorusOffset& v_offset,
                                        Workspace& ws) {
  // The ears reuse the first d-2 star faces; two faces are freed.
  hole.clear();
  const std::size_t ears = ws.ears.size();
  for (std::size_t k = 0; k < ears; ++k) {
    const Workspace::Ear& e = ws.ears[k];
    const std::uint32_t f = ws.star_faces[k];
    Workspace::LinkVertex& a = ws.link[static_cast<std::size_t>(e.prev)];
    const Workspace::LinkVertex& b = ws.link[static_cast<std::size_t>(e.mid)];
    const Workspace::LinkVertex& c = ws.link[static_cast<std::size_t>(e.next)];
    const TorusOffset shift = set_face(f, a.v, b.v, c.v, a.o, b.o, c.o);
    if (k == 0) v_offset = TorusOffset{} - shift;
    // Edges: prev->mid (opposite corner 2), mid->next (opposite 0); the
    // diagonal next->prev (opposite 1) becomes the polygon edge prev->next.
    link(3 * f + 2, a.outer);
    link(3 * f + 0, b.outer);
    if (k + 1 < ears) {
      a.outer = 3 * f + 1;
    } else {
      link(3 * f + 1, c.outer);  // the last ear closes the polygon
    }
    hole.push_back(f);
  }
  for (std::size_t k = ears; k < ws.star_faces.size(); ++k) {
    const std::uint32_t f = ws.star_faces[k];
    for (int i = 0; i < 3; ++i) vertex_[3 * f + i] = kNone;
    ws.free.push_back(f);
  }
  corner_of_[v] = kNone;
}

bool TorusTriangulation::insert(std::uint32_t v, const Point2& p, std::uint32_t f, TorusOffset po,
                                std::vector<std::uint32_t>& star, Workspace& ws, const Zone* zone) {
  return zone ? insert_in<true>(v, p, f, po, star, ws, zone) : insert_in<false>(v, p, f, po, star, ws, nullptr);
}

template <bool kZoned>
bool TorusTriangulation::insert_in(std::uint32_t v, const Point2& p, std::uint32_t f, TorusOffset po,
                                   std::vector<std::uint32_t>& star, Workspace& ws, const Zone* zone) {
  if (!face_alive(f)) throw std::logic_error("the insertion face is not a face");
  if (outside<kZoned>(zone, f)) return false;
  // Cocircular points: start from p's own face.
  if (side_of_circle(f, p, po) <= 0 && !locate(p, f, po, zone)) return false;
  if (!flood_conflicts<kZoned>(p, f, po, ws, zone)) return false;
  if (validity_ == Validity::OneSheet)
    for (const Workspace::BoundaryEdge& edge : ws.boundary)
      if (edge_too_long_for_one_sheet(p, edge.op, points_[edge.a], edge.oa)) return false;
  commit_insertion(v, p, star, ws, zone);
  return true;
}

template <bool kZoned>
bool TorusTriangulation::flood_conflicts(const Point2& p, std::uint32_t f, TorusOffset po, Workspace& ws,
                                         const Zone* zone) {
  // Epochs of 64 bits, in the workspace's lane: they never run out and no
  // two workspaces' marks are equal.
  const std::uint64_t epoch = ++ws.epoch * kEpochLanes + ws.lane;
  const std::uint64_t in = 2 * epoch, out = 2 * epoch + 1;
  // Bowyer-Watson: flood the faces whose circle holds the point strictly,
  // depth first and counterclockwise (each face's edges after the one it was
  // entered by), so the boundary edges come out in counterclockwise order
  // around the region: edge k's successor is edge k+1. The region's faces
  // form a tree across their shared edges (no vertex inside the region).
  ws.conflicts.clear();
  ws.boundary.clear();
  ws.flood.clear();
  mark_[f] = in;
  mark_po_[f] = po;
  ws.conflicts.push_back({f, po});
  ws.flood.push_back({f, po, 0, 3});
  while (!ws.flood.empty()) {
    Workspace::FloodStep& step = ws.flood.back();
    if (step.left == 0) {
      ws.flood.pop_back();
      continue;
    }
    const int e = step.edge;
    step.edge = static_cast<std::uint8_t>(ccw(e));
    --step.left;
    const std::uint32_t cf = step.f;
    const TorusOffset cpo = step.po;
    const std::uint32_t half = adj_[3 * cf + static_cast<std::uint32_t>(e)];
    const std::uint32_t h = half / 3;
    if (outside<kZoned>(zone, h)) return false;  // nothing has changed yet
    const int j = static_cast<int>(half % 3);
    const std::uint32_t ca = 3 * cf + static_cast<std::uint32_t>(ccw(e)),
                        cb = 3 * cf + static_cast<std::uint32_t>(cw(e));
    // The shared vertex a sits at corner cw(j) of h: move the point's offset into h's frame.
    const TorusOffset poh = cpo + (offset_[3 * h + static_cast<std::uint32_t>(cw(j))] - offset_[ca]);
    if (mark_[h] == in || mark_[h] == out) {
      // A face met again in another periodic copy: the region and its
      // neighbours wrap around the torus, which the plane's operation below
      // cannot express; a conflict face met again closes a cycle, which a
      // planar conflict region has not. Nothing has changed yet.
      if (mark_po_[h] != poh || mark_[h] == in) return false;
    } else {
      mark_po_[h] = poh;
      if (side_of_circle(h, p, poh) > 0) {
        mark_[h] = in;
        ws.conflicts.push_back({h, poh});
        ws.flood.push_back({h, poh, static_cast<std::uint8_t>(ccw(j)), 2});
        continue;
      }
      mark_[h] = out;
    }
    ws.boundary.push_back({vertex_[ca], vertex_[cb], offset_[ca], offset_[cb], cpo, half});
  }
  return true;
}

void TorusTriangulation::commit_insertion(std::uint32_t v, const Point2& p, std::vector<std::uint32_t>& star,
                                          Workspace& ws, const Zone* zone) {
  // One face (a, b, v) per boundary edge a->b.
  const std::size_t b = ws.boundary.size();
  points_[v] = p;
  star.resize(b);
  for (std::size_t k = 0; k < b; ++k) star[k] = k < ws.conflicts.size() ? ws.conflicts[k].f : new_face(ws, zone);
  for (std::size_t k = 0; k < b; ++k) {
    const Workspace::BoundaryEdge& edge = ws.boundary[k];
    const std::uint32_t t = star[k];
    set_face(t, edge.a, edge.b, v, edge.oa, edge.ob, edge.op);
    link(3 * t + 2, edge.outer);
  }
  for (std::size_t k = 0; k < b; ++k) {
    // The edge b->v of face k pairs with v->b of the next face, whose edge starts at b.
    const Workspace::BoundaryEdge& edge = ws.boundary[k];
    const std::size_t succ = k + 1 == b ? 0 : k + 1;
    const Workspace::BoundaryEdge& next = ws.boundary[succ];
    if (next.a != edge.b || next.oa - next.op != edge.ob - edge.op)
      throw std::logic_error("the conflict region is not a disc");
    link(3 * star[k] + 0, 3 * star[succ] + 1);
  }
}

bool TorusTriangulation::locate(const Point2& p, std::uint32_t& f, TorusOffset& po, const Zone* zone) const {
  // Visibility walk: cross an edge that has p strictly on its far side. It
  // ends in a Delaunay triangulation, at the face that holds p (a point
  // inside a triangle or on an edge is strictly inside its circle).
  for (std::size_t steps = 0; steps <= face_capacity(); ++steps) {
    int exit = -1;
    for (int e = 0; e < 3 && exit < 0; ++e) {
      const std::uint32_t ca = 3 * f + static_cast<std::uint32_t>(ccw(e)),
                          cb = 3 * f + static_cast<std::uint32_t>(cw(e));
      if (torus_orientation(points_[vertex_[ca]], points_[vertex_[cb]], p, offset_[ca], offset_[cb], po) < 0) exit = e;
    }
    if (exit < 0) {
      if (side_of_circle(f, p, po) <= 0) break;
      return true;
    }
    const std::uint32_t half = adj_[3 * f + static_cast<std::uint32_t>(exit)];
    const std::uint32_t ca = 3 * f + static_cast<std::uint32_t>(ccw(exit));
    const std::uint32_t h = half / 3;
    if (outside(zone, h)) return false;
    const std::uint32_t ha = 3 * h + static_cast<std::uint32_t>(cw(static_cast<int>(half % 3)));
    po = po + (offset_[ha] - offset_[ca]);
    f = h;
  }
  throw std::logic_error("no face is in conflict with the inserted point");
}

std::string TorusTriangulation::check() const {
  std::ostringstream failure;
  std::size_t alive = 0;
  for (std::uint32_t f = 0; f < face_capacity(); ++f) {
    if (!face_alive(f)) continue;
    ++alive;
    const TorusOffset* o = &offset_[3 * f];
    if (std::min({o[0].x, o[1].x, o[2].x}) != 0 || std::min({o[0].y, o[1].y, o[2].y}) != 0) {
      failure << "face " << f << " is not normalized";
      return failure.str();
    }
    const std::uint32_t* v = &vertex_[3 * f];
    if (torus_orientation(points_[v[0]], points_[v[1]], points_[v[2]], o[0], o[1], o[2]) <= 0) {
      failure << "face " << f << " is not counterclockwise";
      return failure.str();
    }
    for (int i = 0; i < 3; ++i) {
      if (!vertex_alive(v[i]) || vertex_[corner_of_[v[i]]] != v[i]) {
        failure << "vertex " << v[i] << " has a wrong corner";
        return failure.str();
      }
      const std::uint32_t half = adj_[3 * f + i];
      const std::uint32_t g = half / 3;
      const int j = static_cast<int>(half % 3);
      if (half >= adj_.size() || !face_alive(g) || adj_[half] != 3 * f + static_cast<std::uint32_t>(i)) {
        failure << "face " << f << " edge " << i << " has no symmetric neighbour";
        return failure.str();
      }
      const std::uint32_t fa = 3 * f + ccw(i), fb = 3 * f + cw(i), ga = 3 * g + cw(j), gb = 3 * g + ccw(j);
      if (vertex_[fa] != vertex_[ga] || vertex_[fb] != vertex_[gb] ||
          offset_[fb] - offset_[fa] != offset_[gb] - offset_[ga]) {
        failure << "face " << f << " edge " << i << " disagrees with its neighbour";
        return failure.str();
      }
      // Locally Delaunay: the neighbour's far vertex, in f's frame, is not inside.
      const TorusOffset far = offset_[half] + (offset_[fa] - offset_[ga]);
      if (side_of_circle(f, points_[vertex_[half]], far) > 0) {
        failure << "edge " << i << " of face " << f << " is not locally Delaunay";
        return failure.str();
      }
    }
  }
  std::size_t vertices = 0;
  for (std::uint32_t v = 0; v < points_.size(); ++v) vertices += vertex_alive(v) ? 1 : 0;
  if (alive != 2 * vertices) {
    failure << alive << " faces for " << vertices << " vertices";
    return failure.str();
  }
  return "";
}

std::vector<TorusTriangulation::Edge> TorusTriangulation::edges() const {
  std::vector<TorusFace> faces;
  for (std::uint32_t f = 0; f < face_capacity(); ++f)
    if (face_alive(f))
      faces.push_back({{vertex_[3 * f], vertex_[3 * f + 1], vertex_[3 * f + 2]},
                       {offset_[3 * f], offset_[3 * f + 1], offset_[3 * f + 2]}});
  return edges_of(faces);
}

std::vector<TorusTriangulation::Edge> TorusTriangulation::edges_of(const std::vector<TorusFace>& faces) {
  std::vector<Edge> out;
  for (const TorusFace& face : faces)
    for (int i = 0; i < 3; ++i) {
      const int a = ccw(i), b = cw(i);
      if (face.vertex[a] < face.vertex[b])
        out.push_back({face.vertex[a], face.vertex[b], face.offset[b] - face.offset[a]});
    }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace fpo::gen
