// SPDX-License-Identifier: GPL-3.0-or-later
// Lloyd relaxation on CGAL's periodic Delaunay triangulation (torus/cgal_periodic.h).
#include "methods/baselines/lloyd.h"

#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "methods/baselines/baselines.h"
#include "torus/cgal_periodic.h"
#include "torus/random_points.h"

namespace fpo::gen::analysis {
namespace {

using Kernel = cgal::Kernel;
using Triangulation = cgal::PeriodicDelaunay<>;
using Vertex_handle = Triangulation::Vertex_handle;
using Face_handle = Triangulation::Face_handle;
using CgalPoint = Triangulation::Point;
using Offset = Triangulation::Offset;
using PointMap = CGAL::Pointer_property_map<CgalPoint>::const_type;
using SortTraits = CGAL::Spatial_sort_traits_adapter_2<Kernel, PointMap>;

using cgal::circumcentre_from;
using cgal::face_point;

// Area and centroid of vertex v's Voronoi cell: the polygon of the incident
// faces' circumcentres, each taken relative to v as that face sees it (a face
// may see v through a periodic offset), which also keeps the shoelace sums
// small. Computed here rather than by CGAL's circumcenter(), whose
// offset-aware traits cost a heap allocation per call.
void cell_of(const Triangulation& t, Vertex_handle v, std::vector<Point2>& polygon, double& area, Point2& centroid) {
  polygon.clear();
  auto face = t.incident_faces(v), done = face;
  do {
    const int i = face->index(v);
    polygon.push_back(circumcentre_from(face_point(t, face, i), face_point(t, face, Triangulation::ccw(i)),
                                        face_point(t, face, Triangulation::cw(i))));
  } while (++face != done);

  double twice_area = 0, cx = 0, cy = 0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Point2& a = polygon[k];
    const Point2& b = polygon[(k + 1) % polygon.size()];
    const double cross = a.x * b.y - b.x * a.y;
    twice_area += cross;
    cx += (a.x + b.x) * cross;
    cy += (a.y + b.y) * cross;
  }
  area = twice_area / 2;
  const CgalPoint& p = v->point();
  centroid = {wrap01(p.x() + cx / (3 * twice_area)), wrap01(p.y() + cy / (3 * twice_area))};
}

}  // namespace

VoronoiCells toroidal_voronoi_cells(const PointList& points) {
  if (points.empty()) throw std::invalid_argument("Voronoi cells: no points");
  std::vector<CgalPoint> input;
  input.reserve(points.size());
  for (const Point2& p : points) input.emplace_back(p.x, p.y);
  // Points go in by index until CGAL leaves its 9-sheeted covering (Lloyd's
  // points started uniform, so index order is spread out), then the rest in
  // Hilbert order by the plain kernel, each located from the last vertex's
  // face. (CGAL's own range insertion sorts with the periodic traits, whose
  // comparator copies an exact-arithmetic domain per comparison: most of an
  // iteration's time.)
  Triangulation t;  // the default domain is the unit square
  const auto insert = [&](std::size_t i, Face_handle hint) {
    const Vertex_handle v = t.insert(input[i], hint);
    v->info() = static_cast<std::uint32_t>(i);
    return v->face();
  };
  std::size_t spread = 0;
  do insert(spread++, Face_handle());
  while (spread < input.size() && !t.is_1_cover());  // an empty triangulation counts as a 1-cover
  std::vector<std::size_t> order(input.size() - spread);
  std::iota(order.begin(), order.end(), spread);
  CGAL::spatial_sort(order.begin(), order.end(), SortTraits(CGAL::make_property_map(std::as_const(input))));
  Face_handle hint;
  for (std::size_t i : order) hint = insert(i, hint);
  if (t.number_of_vertices() != points.size())
    throw std::invalid_argument("Voronoi cells: " + std::to_string(points.size() - t.number_of_vertices()) +
                                " coincident points");

  VoronoiCells cells;
  cells.centroids.resize(points.size());
  cells.areas.resize(points.size());
  // In CGAL's 9-sheeted covering (few points) every point has 8 copies; each
  // original, visited once, has the same cell as its copies.
  std::vector<Point2> polygon;
  for (auto v = t.unique_vertices_begin(); v != t.unique_vertices_end(); ++v) {
    const std::uint32_t i = t.get_original_vertex(v)->info();
    cell_of(t, v, polygon, cells.areas[i], cells.centroids[i]);
  }
  return cells;
}

PointList lloyd_relax(PointList start, std::uint32_t iterations) {
  for (std::uint32_t it = 0; it < iterations; ++it) start = toroidal_voronoi_cells(start).centroids;
  return start;
}

PointList lloyd_points(std::size_t n, std::uint64_t seed, std::uint32_t iterations) {
  return lloyd_relax(uniform_random_points(n, seed), iterations);
}

}  // namespace fpo::gen::analysis
