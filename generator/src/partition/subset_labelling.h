// SPDX-License-Identifier: GPL-3.0-or-later
// A split of a point set into k subsets under exchanges of points between
// subsets, keeping each point's nearest neighbour within its own subset up
// to date: the state the refined partitioner works on.
#pragma once

#include <cmath>
#include <cstdint>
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
  double swap_gain(std::uint32_t p, std::uint32_t r, double floor2) const;
  void swap(std::uint32_t p, std::uint32_t r);

 private:
  // The member of subset j nearest to point e other than e and `skip`, ties
  // to the lower index: members_[j].nearest(points_[e], e, skip).
  NearestMember nearest_in(std::uint32_t j, std::uint32_t e, std::uint32_t skip = kNoPoint) const;
  void find_nearest(std::uint32_t x);
  // Calls act(x, d2) for the members x of subset j other than e within
  // `reach` of point e for which takes(x, d2), in the grid's order (which
  // sums and owner lists depend on). That order matters only when two or
  // more qualify, so e's list, when it reaches that far, answers first and
  // the grid is walked only then. act may change what takes reads of x only.
  template <class Takes, class Act>
  void for_each_taker(std::uint32_t j, std::uint32_t e, double reach, Takes&& takes, Act&& act) const {
    const double reach2 = reach * reach;
    if (near_ != nullptr && reach2 <= near_->radius2()) {
      const NeighbourLists::Neighbour* first = nullptr;
      bool several = false;
      for (const auto& neighbour : near_->of(e)) {
        if (!(neighbour.distance2 <= reach2)) break;
        if (label_[neighbour.index] != j || !takes(neighbour.index, neighbour.distance2)) continue;
        if (first != nullptr) {
          several = true;
          break;
        }
        first = &neighbour;
      }
      if (!several) {
        if (first != nullptr) act(first->index, first->distance2);
        return;
      }
    }
    members_[j].for_each_near(points_[e], reach, [&](std::uint32_t x, double d2) {
      if (x != e && takes(x, d2)) act(x, d2);
    });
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
};

}  // namespace fpo::gen
