// SPDX-License-Identifier: GPL-3.0-or-later
// A split of a point set into k subsets under exchanges of points between
// subsets, keeping each point's nearest neighbour within its own subset up
// to date: the state the refined partitioner works on.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "partition/max_tree.h"
#include "partition/neighbour_lists.h"
#include "partition/owner_lists.h"
#include "torus/point.h"
#include "torus/point_grid.h"

namespace fpo::gen {

class SubsetLabelling {
 public:
  // labels[i] in [0, k) is point i's subset. `points` (and `near`) must
  // outlive this. With `near` (lists of the same points), nearest-member
  // queries scan a point's list first and search the subset's grid only
  // when no member is listed: the same answers, far fewer grid walks.
  SubsetLabelling(const PointList& points, std::uint32_t k, std::vector<std::uint32_t> labels,
                  const NeighbourLists* near = nullptr);

  std::uint32_t subsets() const { return static_cast<std::uint32_t>(members_.size()); }
  const std::vector<std::uint32_t>& labels() const { return label_; }
  std::uint32_t label(std::uint32_t i) const { return label_[i]; }
  const Point2& point(std::uint32_t i) const { return points_[i]; }

  // Squared distance from point i to the nearest other point of its subset.
  double nearest2(std::uint32_t i) const { return nearest2_[i]; }
  // The smallest of those: the worst subset's squared mindist.
  double worst2() const { return -closest_.top_value(); }
  // The sum over points of the distance to that nearest point: n / k times
  // the sum of the subsets' average mindists.
  double sum_nearest() const;

  // The member of subset j nearest to point e (e itself excluded).
  std::uint32_t nearest_member(std::uint32_t j, std::uint32_t e) const;
  // The change of sum_nearest() if points p and r (of different subsets)
  // swapped subsets; -infinity if either would come closer than
  // sqrt(floor2) to a point of its new subset.
  // A gain at most `bar` may come back as any value at most bar (cheaper:
  // callers that only look for gains above bar get the same answers).
  double swap_gain(std::uint32_t p, std::uint32_t r, double floor2,
                   double bar = -std::numeric_limits<double>::infinity()) const;
  void swap(std::uint32_t p, std::uint32_t r);

 private:
  // The member of subset j nearest to point e other than e and `skip`, ties
  // to the lower index: members_[j].nearest(points_[e], e, skip).
  NearestMember nearest_in(std::uint32_t j, std::uint32_t e, std::uint32_t skip = kNoPoint) const;
  void find_nearest(std::uint32_t x);
  // Calls act(x, d2) for the members x of subset j other than e within
  // `reach` of point e for which takes(x, d2), in the order the subset's grid
  // walk visits them (sums and owner lists depend on it). Only points nearer
  // to e than to their own nearest point qualify (takes must imply d2 <=
  // nearest2_[x]), so they are in e's list, or beyond it and lonely: the
  // lists and the lonely points name them, when those are few, and the grid
  // only orders them: by cell rank, and within a cell by its storage order.
  // act may change what takes reads of x only.
  template <class Takes, class Act>
  void for_each_taker(std::uint32_t j, std::uint32_t e, double reach, Takes&& takes, Act&& act) const {
    const TorusGrid& grid = members_[j];
    const double reach2 = reach * reach;
    const bool beyond = near_ != nullptr && reach2 > near_->radius2();
    if (near_ == nullptr || (beyond && lonely_.size() > kLonelyScan)) {
      grid.for_each_near(points_[e], reach, [&](std::uint32_t x, double d2) {
        if (x != e && takes(x, d2)) act(x, d2);
      });
      return;
    }
    takers_.clear();
    for (const auto& neighbour : near_->of(e)) {
      if (!(neighbour.distance2 <= reach2)) break;
      if (label_[neighbour.index] == j && takes(neighbour.index, neighbour.distance2))
        takers_.push_back({0, neighbour.index, neighbour.distance2});
    }
    if (beyond)
      for (const std::uint32_t x : lonely_) {
        if (label_[x] != j || x == e) continue;
        const double d2 = torus_distance2(points_[e], points_[x]);
        if (d2 > near_->radius2() && d2 <= reach2 && takes(x, d2)) takers_.push_back({0, x, d2});
      }
    if (takers_.size() == 1) act(takers_[0].index, takers_[0].distance2);
    if (takers_.size() < 2) return;
    for (Taker& taker : takers_) taker.rank = grid.visit_rank(points_[e], reach, points_[taker.index]);
    std::sort(takers_.begin(), takers_.end(), [](const Taker& a, const Taker& b) { return a.rank < b.rank; });
    for (std::size_t first = 0, last; first < takers_.size(); first = last) {
      for (last = first + 1; last < takers_.size() && takers_[last].rank == takers_[first].rank;) ++last;
      if (last - first == 1) {
        act(takers_[first].index, takers_[first].distance2);
        continue;
      }
      grid.for_each_in_cell(points_[takers_[first].index], [&](std::uint32_t x) {
        for (std::size_t t = first; t < last; ++t)
          if (takers_[t].index == x) act(x, takers_[t].distance2);
      });
    }
  }
  void offer(std::uint32_t c);
  void set_nearest(std::uint32_t x, double d2, std::uint32_t partner);

  const PointList& points_;
  const NeighbourLists* near_;
  std::vector<TorusGrid> members_;  // per subset
  std::vector<std::uint32_t> label_;
  std::vector<double> nearest2_;
  OwnerLists partners_;              // each point is owned by its nearest same-subset point
  MaxTree closest_;                  // -nearest2, for the worst point
  MaxTree widest_;                   // nearest2, bounding every search for affected points
  std::vector<std::uint32_t> lost_;  // scratch: points whose nearest point left
  struct Taker {
    std::size_t rank;  // of its cell in the grid walk
    std::uint32_t index;
    double distance2;
  };
  mutable std::vector<Taker> takers_;  // scratch of for_each_taker
  mutable std::vector<double> again_;  // scratch of swap_gain
  // With lists: the points whose nearest point lies beyond them (a superset
  // if the lists grow), and where each is in lonely_ (kNoPoint: absent).
  static constexpr std::size_t kLonelyScan = 48;  // more: walk the grid
  std::vector<std::uint32_t> lonely_, lonely_at_;
};

}  // namespace fpo::gen
