// SPDX-License-Identifier: GPL-3.0-or-later
#include "triangulation/torus_triangulation.h"

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace fpo::gen {
namespace {

// Shifts a face's offsets so that the smallest is 0 on each axis: one stored
// copy per triangle, and offsets stay small.
void normalize(TorusOffset o[3]) {
  const std::int8_t mx = std::min(o[0].x, std::min(o[1].x, o[2].x));
  const std::int8_t my = std::min(o[0].y, std::min(o[1].y, o[2].y));
  if ((mx | my) == 0) return;
  for (int i = 0; i < 3; ++i) o[i] = o[i] - TorusOffset{mx, my};
}

}  // namespace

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
    TorusOffset o[3] = {faces[f].offset[0], faces[f].offset[1], faces[f].offset[2]};
    normalize(o);
    for (int i = 0; i < 3; ++i) {
      if (faces[f].vertex[i] >= n) throw std::invalid_argument("face vertex out of range");
      vertex_[3 * f + i] = faces[f].vertex[i];
      offset_[3 * f + i] = o[i];
      corner_of_[faces[f].vertex[i]] = 3 * f + static_cast<std::uint32_t>(i);
    }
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

double TorusTriangulation::squared_mindist(std::uint32_t v, bool& star_too_big) const {
  const std::uint32_t start = corner_of_[v];
  std::uint32_t f = start / 3;
  int i = static_cast<int>(start % 3);
  double best = std::numeric_limits<double>::infinity();
  const Point2& pv = points_[v];
  double xmin = pv.x, xmax = pv.x, ymin = pv.y, ymax = pv.y;
  const std::uint32_t first = f;
  do {
    const TorusCorner a = corner(f, i), b = corner(f, ccw(i));
    best = std::min(best, torus_distance2(a, b));
    // As CGAL translates: the point plus its offset relative to v, in doubles.
    const double bx = b.p.x + (b.ox - a.ox), by = b.p.y + (b.oy - a.oy);
    xmin = std::min(xmin, bx);
    xmax = std::max(xmax, bx);
    ymin = std::min(ymin, by);
    ymax = std::max(ymax, by);
    const std::uint32_t half = adj_[3 * f + static_cast<std::uint32_t>(ccw(i))];
    f = half / 3;
    i = ccw(static_cast<int>(half % 3));
  } while (f != first);
  const double dx = xmax - xmin, dy = ymax - ymin;
  star_too_big = dx * dx + dy * dy > kOneSheetEdge2;
  return best;
}

std::uint32_t TorusTriangulation::new_face() {
  if (!free_.empty()) {
    const std::uint32_t f = free_.back();
    free_.pop_back();
    return f;
  }
  const auto f = static_cast<std::uint32_t>(vertex_.size() / 3);
  vertex_.insert(vertex_.end(), 3, kNone);
  offset_.insert(offset_.end(), 3, TorusOffset{});
  adj_.insert(adj_.end(), 3, kNone);
  mark_.push_back(0);
  mark_po_.push_back(TorusOffset{});
  return f;
}

void TorusTriangulation::set_face(std::uint32_t f, const std::uint32_t v[3], const TorusOffset o[3]) {
  TorusOffset normal[3] = {o[0], o[1], o[2]};
  normalize(normal);
  for (int i = 0; i < 3; ++i) {
    vertex_[3 * f + i] = v[i];
    offset_[3 * f + i] = normal[i];
    corner_of_[v[i]] = 3 * f + static_cast<std::uint32_t>(i);
  }
}

bool TorusTriangulation::remove(std::uint32_t v, std::vector<std::uint32_t>& hole, TorusOffset& v_offset) {
  // The star, counterclockwise: link vertex k and the polygon edge k -> k+1,
  // in v's frame (v at offset 0).
  star_faces_.clear();
  link_.clear();
  {
    const std::uint32_t start = corner_of_[v];
    std::uint32_t f = start / 3;
    int i = static_cast<int>(start % 3);
    const std::uint32_t first = f;
    do {
      star_faces_.push_back(f);
      const TorusOffset ov = offset_[3 * f + i];
      if (vertex_[3 * f + ccw(i)] == v) return false;  // v next to its own copy: nothing changed yet
      link_.push_back({vertex_[3 * f + ccw(i)], offset_[3 * f + ccw(i)] - ov, adj_[3 * f + i]});
      const std::uint32_t half = adj_[3 * f + static_cast<std::uint32_t>(ccw(i))];
      f = half / 3;
      i = ccw(static_cast<int>(half % 3));
    } while (f != first);
  }
  const int d = static_cast<int>(link_.size());
  if (d < 3) throw std::logic_error("a vertex of degree below 3");

  // Ear clipping by empty circles: an ear (prev, mid, next) that turns left
  // and whose circle holds no other polygon vertex strictly inside is a face
  // of the hole's Delaunay triangulation (the polygon is star-shaped from v).
  ears_.clear();
  next_in_polygon_.resize(static_cast<std::size_t>(d));
  for (int k = 0; k < d; ++k) next_in_polygon_[static_cast<std::size_t>(k)] = (k + 1) % d;
  auto P = [&](int k) -> const Point2& { return points_[link_[static_cast<std::size_t>(k)].v]; };
  auto O = [&](int k) { return link_[static_cast<std::size_t>(k)].o; };
  auto next = [&](int k) { return next_in_polygon_[static_cast<std::size_t>(k)]; };
  int remaining = d, prev = d - 1, failures = 0;
  while (remaining > 3) {
    const int mid = next(prev), nx = next(mid);
    bool ear = torus_orientation(P(prev), P(mid), P(nx), O(prev), O(mid), O(nx)) > 0;
    for (int q = next(nx); ear && q != prev; q = next(q))
      ear = torus_side_of_circle(P(prev), P(mid), P(nx), P(q), O(prev), O(mid), O(nx), O(q)) <= 0;
    if (ear) {
      if (validity_ == Validity::OneSheet && edge_too_long_for_one_sheet(P(prev), O(prev), P(nx), O(nx))) return false;
      ears_.push_back({prev, mid, nx});
      next_in_polygon_[static_cast<std::size_t>(prev)] = nx;
      --remaining;
      failures = 0;
    } else {
      prev = mid;
      if (++failures > remaining) throw std::logic_error("no Delaunay ear in a vertex's hole");
    }
  }
  {
    const int mid = next(prev);
    ears_.push_back({prev, mid, next(mid)});
  }

  // Commit: the ears reuse the first d-2 star faces; two faces are freed.
  hole.clear();
  for (std::size_t k = 0; k < ears_.size(); ++k) {
    const Ear& e = ears_[k];
    const std::uint32_t f = star_faces_[k];
    const std::uint32_t vs[3] = {link_[static_cast<std::size_t>(e.prev)].v, link_[static_cast<std::size_t>(e.mid)].v,
                                 link_[static_cast<std::size_t>(e.next)].v};
    const TorusOffset os[3] = {O(e.prev), O(e.mid), O(e.next)};
    set_face(f, vs, os);
    if (k == 0) v_offset = offset_[3 * f] - os[0];
    // Edges: prev->mid (opposite corner 2), mid->next (opposite 0); the
    // diagonal next->prev (opposite 1) becomes the polygon edge prev->next.
    link(3 * f + 2, link_[static_cast<std::size_t>(e.prev)].outer);
    link(3 * f + 0, link_[static_cast<std::size_t>(e.mid)].outer);
    if (k + 1 < ears_.size()) {
      link_[static_cast<std::size_t>(e.prev)].outer = 3 * f + 1;
    } else {
      link(3 * f + 1, link_[static_cast<std::size_t>(e.next)].outer);  // the last ear closes the polygon
    }
    hole.push_back(f);
  }
  for (std::size_t k = ears_.size(); k < star_faces_.size(); ++k) {
    const std::uint32_t f = star_faces_[k];
    for (int i = 0; i < 3; ++i) vertex_[3 * f + i] = kNone;
    free_.push_back(f);
  }
  corner_of_[v] = kNone;
  return true;
}

bool TorusTriangulation::insert(std::uint32_t v, const Point2& p, std::uint32_t f, TorusOffset po,
                                std::vector<std::uint32_t>& star) {
  if (epoch_ >= std::numeric_limits<std::uint32_t>::max() / 2 - 1) {
    std::fill(mark_.begin(), mark_.end(), 0);
    epoch_ = 0;
  }
  ++epoch_;
  const std::uint32_t in = 2 * epoch_, out = 2 * epoch_ + 1;
  if (!face_alive(f)) throw std::logic_error("the insertion face is not a face");
  if (side_of_circle(f, p, po) <= 0) locate(p, f, po);  // cocircular points: start from p's own face

  // Bowyer-Watson: flood the faces whose circle holds the point strictly.
  conflicts_.clear();
  boundary_.clear();
  mark_[f] = in;
  mark_po_[f] = po;
  conflicts_.push_back({f, po});
  for (std::size_t k = 0; k < conflicts_.size(); ++k) {
    const Conflict c = conflicts_[k];
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t half = adj_[3 * c.f + e];
      const std::uint32_t h = half / 3;
      const std::uint32_t ca = 3 * c.f + static_cast<std::uint32_t>(ccw(e)),
                          cb = 3 * c.f + static_cast<std::uint32_t>(cw(e));
      // The shared vertex a sits at corner cw(j) of h: move the point's offset into h's frame.
      const std::uint32_t ha = 3 * h + static_cast<std::uint32_t>(cw(static_cast<int>(half % 3)));
      const TorusOffset poh = c.po + (offset_[ha] - offset_[ca]);
      if (mark_[h] == in || mark_[h] == out) {
        // A face met again in another periodic copy: the region and its
        // neighbours wrap around the torus, which the plane's operation below
        // cannot express. Nothing has changed yet.
        if (mark_po_[h] != poh) return false;
        if (mark_[h] == in) continue;
      } else {
        mark_po_[h] = poh;
        if (side_of_circle(h, p, poh) > 0) {
          mark_[h] = in;
          conflicts_.push_back({h, poh});
          continue;
        }
        mark_[h] = out;
      }
      boundary_.push_back({vertex_[ca], vertex_[cb], offset_[ca], offset_[cb], c.po, half});
    }
  }
  if (validity_ == Validity::OneSheet)
    for (const BoundaryEdge& b : boundary_)
      if (edge_too_long_for_one_sheet(p, b.op, points_[b.a], b.oa)) return false;

  // Commit: one face (a, b, v) per boundary edge a->b.
  points_[v] = p;
  star.clear();
  for (std::size_t k = 0; k < boundary_.size(); ++k)
    star.push_back(k < conflicts_.size() ? conflicts_[k].f : new_face());
  for (std::size_t k = 0; k < boundary_.size(); ++k) {
    const BoundaryEdge& b = boundary_[k];
    const std::uint32_t t = star[k];
    const std::uint32_t vs[3] = {b.a, b.b, v};
    const TorusOffset os[3] = {b.oa, b.ob, b.op};
    set_face(t, vs, os);
    link(3 * t + 2, b.outer);
  }
  for (std::size_t k = 0; k < boundary_.size(); ++k) {
    // The edge b->v of face k pairs with v->b of the face whose edge starts at b.
    const BoundaryEdge& b = boundary_[k];
    const TorusOffset rel = b.ob - b.op;
    std::size_t succ = 0;
    while (succ < boundary_.size() && !(boundary_[succ].a == b.b && boundary_[succ].oa - boundary_[succ].op == rel))
      ++succ;
    if (succ == boundary_.size()) throw std::logic_error("the conflict region is not a disc");
    link(3 * star[k] + 0, 3 * star[succ] + 1);
  }
  return true;
}

void TorusTriangulation::locate(const Point2& p, std::uint32_t& f, TorusOffset& po) const {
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
      return;
    }
    const std::uint32_t half = adj_[3 * f + static_cast<std::uint32_t>(exit)];
    const std::uint32_t ca = 3 * f + static_cast<std::uint32_t>(ccw(exit));
    const std::uint32_t h = half / 3;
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
