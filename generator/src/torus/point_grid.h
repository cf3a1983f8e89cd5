// SPDX-License-Identifier: GPL-3.0-or-later
// The one point grid of the generator: a uniform grid over the unit torus
// holding a changing subset of a point array (members are indices), with
// nearest-member and fixed-radius queries, for the partitioners and the
// incremental baselines (best candidate, dart throwing). No CGAL.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "torus/point.h"

namespace fpo::gen {

inline constexpr std::uint32_t kNoPoint = std::numeric_limits<std::uint32_t>::max();

struct NearestMember {
  std::uint32_t index = kNoPoint;  // kNoPoint if no member qualifies
  double distance2 = std::numeric_limits<double>::infinity();
};

class TorusGrid {
 public:
  // `points` must outlive the grid and may grow (members are indices into
  // it). The cells are sized for about `typical_members` members; the grid
  // starts empty.
  TorusGrid(const PointList& points, std::size_t typical_members);

  int cells_per_side() const { return cells_per_side_; }
  // Re-buckets the members into cells_per_side^2 cells (1 .. 2048), for a
  // grid whose membership grows by orders of magnitude.
  void set_cells_per_side(int cells_per_side);

  void insert(std::uint32_t index);
  void erase(std::uint32_t index);  // a member
  std::size_t size() const { return size_; }

  // Calls visit(index) for every member, in no particular order.
  template <class Visit>
  void for_each(Visit&& visit) const {
    for (const auto& cell : cells_)
      for (const Member& member : cell) visit(member.index);
  }

  // The member nearest to q other than `skip` and `skip_too`; ties go to the
  // lower index, so results never depend on insertion order.
  NearestMember nearest(const Point2& q, std::uint32_t skip = kNoPoint, std::uint32_t skip_too = kNoPoint) const;

  // The squared distance from q to its nearest member when that is at least
  // cutoff2, exactly; when some member is closer than cutoff2 the search stops
  // there and returns a value below cutoff2. +inf when empty; cutoff2 = 0
  // gives the exact nearest distance.
  double nearest_distance2(const Point2& q, double cutoff2 = 0) const;

  // Whether some member lies strictly closer than sqrt(radius2) to q.
  bool any_closer_than(const Point2& q, double radius2) const;

  // Whether a member other than `skip` lies within sqrt(radius2) of q.
  bool any_within(const Point2& q, double radius2, std::uint32_t skip) const;

  // How many members other than `skip` and `skip_too` lie closer than
  // sqrt(radius2) to q.
  std::uint32_t count_closer(const Point2& q, double radius2, std::uint32_t skip,
                             std::uint32_t skip_too = kNoPoint) const;

  // Calls visit(index, squared distance) for every member within `radius` of
  // q, in no particular order. An infinite radius visits all.
  template <class Visit>
  void for_each_near(const Point2& q, double radius, Visit&& visit) const {
    const double radius2 = radius * radius;
    for_each_cell_near(q, radius, [&](const std::vector<Member>& cell) {
      for (const Member& member : cell) {
        const double d2 = torus_distance2(q, member.point);
        if (d2 <= radius2) visit(member.index, d2);
      }
      return true;
    });
  }

  // Where the cell holding p comes in the order in which for_each_near(q,
  // radius) visits cells, for a p within radius of q: two members in cells
  // of different ranks are visited in rank order, two in one cell in the
  // order for_each_in_cell visits them. A caller that already knows which
  // members it wants can so visit them in for_each_near's order without the
  // walk.
  std::size_t visit_rank(const Point2& q, double radius, const Point2& p) const {
    const int g = cells_per_side_;
    const int reach = walk_reach(radius);
    if (2 * reach + 1 > g) return static_cast<std::size_t>(cell_coord(p.y) * g + cell_coord(p.x));
    // The offsets the walk's loops give p's cell: the one in [-reach, reach].
    auto offset = [&](int cell, int centre) {
      const int d = cell - centre;
      return d > reach ? d - g : d < -reach ? d + g : d;
    };
    const int dy = offset(cell_coord(p.y), cell_coord(q.y)), dx = offset(cell_coord(p.x), cell_coord(q.x));
    return static_cast<std::size_t>((dy + reach) * (2 * reach + 1) + (dx + reach));
  }

  // Calls visit(index) for the members in the cell holding p, in the order
  // the searches visit them.
  template <class Visit>
  void for_each_in_cell(const Point2& p, Visit&& visit) const {
    for (const Member& member : cells_[static_cast<std::size_t>(cell_coord(p.y) * cells_per_side_ + cell_coord(p.x))])
      visit(member.index);
  }

 private:
  // Coordinates are copied into the cells: the searches then read memory
  // in order instead of chasing indices.
  struct Member {
    Point2 point;
    std::uint32_t index;
  };

  // Calls visit_cell(cell) for the cells that may hold members within
  // `radius` of q, while it returns true.
  template <class VisitCell>
  void for_each_cell_near(const Point2& q, double radius, VisitCell&& visit_cell) const {
    const int g = cells_per_side_;
    const int reach = walk_reach(radius);
    if (2 * reach + 1 > g) {
      for (const auto& cell : cells_)
        if (!visit_cell(cell)) return;
      return;
    }
    const double cell_width = 1.0 / g;
    const int cx = cell_coord(q.x), cy = cell_coord(q.y);
    for (int dy = -reach; dy <= reach; ++dy) {
      // Only the cells of this row that the disc reaches: the row's vertical
      // gap to q leaves a half-width (one cell of slack against rounding).
      const double gap = dy > 0 ? (cy + dy) * cell_width - q.y : dy < 0 ? q.y - (cy + dy + 1) * cell_width : 0.0;
      if (gap > radius) continue;
      const double half = std::sqrt(std::max(0.0, radius * radius - gap * gap));
      const int x_reach = std::min(reach, static_cast<int>(half * g) + 1);
      const std::size_t row = static_cast<std::size_t>(wrap(cy + dy) * g);
      for (int dx = -x_reach; dx <= x_reach; ++dx)
        if (!visit_cell(cells_[row + static_cast<std::size_t>(wrap(cx + dx))])) return;
    }
  }

  // Members within radius lie at most floor(radius * g) + 1 cells away; when
  // 2 * that + 1 exceeds g, the walk visits every cell once, in storage order.
  int walk_reach(double radius) const {
    const double scaled = radius * cells_per_side_;
    return scaled < cells_per_side_ ? static_cast<int>(scaled) + 1 : cells_per_side_;
  }

  // Calls visit(cell, unseen2) for the cells in rings of growing distance
  // around q's cell while it returns true; unseen2 bounds from below the
  // squared distance of members in cells not visited yet (0 while unknown).
  template <class Visit>
  void for_each_ring(const Point2& q, Visit&& visit) const {
    const int g = cells_per_side_;
    const int cx = cell_coord(q.x), cy = cell_coord(q.y);
    const double cell_width = 1.0 / g;
    // Rings stay distinct while 2r + 1 <= g; the cells of ring r + 1 and
    // beyond are at least r cell widths away. Past that, every cell.
    for (int r = 0; 2 * r + 1 <= g; ++r) {
      const double unseen = r * cell_width;
      for (int dy = -r; dy <= r; ++dy) {
        const std::size_t row = static_cast<std::size_t>(wrap(cy + dy) * g);
        const int step = dy == -r || dy == r ? 1 : 2 * r;
        for (int dx = -r; dx <= r; dx += step) {
          const bool last_of_ring = dy == r && dx == r;
          if (!visit(cells_[row + static_cast<std::size_t>(wrap(cx + dx))], last_of_ring ? unseen * unseen : 0.0))
            return;
        }
      }
    }
    for (const auto& cell : cells_)
      if (!visit(cell, 0.0)) return;
  }

  int cell_coord(double c) const {
    const int cell = static_cast<int>(c * cells_per_side_);
    return cell < cells_per_side_ ? cell : cells_per_side_ - 1;
  }
  // For cell coordinates in [-g, 2g): no division in the inner loops.
  int wrap(int c) const { return c < 0 ? c + cells_per_side_ : c >= cells_per_side_ ? c - cells_per_side_ : c; }
  std::vector<Member>& cell_of(const Point2& p) {
    return cells_[static_cast<std::size_t>(cell_coord(p.y) * cells_per_side_ + cell_coord(p.x))];
  }

  const PointList* points_;
  int cells_per_side_;
  std::vector<std::vector<Member>> cells_;
  std::size_t size_ = 0;
};

}  // namespace fpo::gen
