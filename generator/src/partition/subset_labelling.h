// SPDX-License-Identifier: GPL-3.0-or-later
// A split of a point set into k subsets under exchanges of points between
// subsets, keeping each point's nearest neighbour within its own subset up
// to date: the state the refined partitioner works on.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "partition/max_tree.h"
#include "partition/owner_lists.h"
#include "torus/point.h"
#include "torus/point_grid.h"

namespace fpo::gen {

class SubsetLabelling {
 public:
  // labels[i] in [0, k) is point i's subset. `points` must outlive this.
  SubsetLabelling(const PointList& points, std::uint32_t k, std::vector<std::uint32_t> labels);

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
  // How many points of subset j other than e and `skip` lie closer than
  // sqrt(radius2) to point e.
  std::uint32_t count_closer(std::uint32_t j, std::uint32_t e, double radius2, std::uint32_t skip = kNoPoint) const;
  // Calls visit(x) for the points of subset j other than e closer than
  // sqrt(radius2) to point e.
  template <class Visit>
  void for_each_closer(std::uint32_t j, std::uint32_t e, double radius2, Visit&& visit) const {
    members_[j].for_each_near(points_[e], std::sqrt(radius2), [&](std::uint32_t x, double d2) {
      if (x != e && d2 < radius2) visit(x);
    });
  }

  // The change of sum_nearest() if points p and r (of different subsets)
  // swapped subsets; -infinity if either would come closer than
  // sqrt(floor2) to a point of its new subset.
  double swap_gain(std::uint32_t p, std::uint32_t r, double floor2) const;
  void swap(std::uint32_t p, std::uint32_t r);

 private:
  void find_nearest(std::uint32_t x);
  void offer(std::uint32_t c);
  void set_nearest(std::uint32_t x, double d2, std::uint32_t partner);

  const PointList& points_;
  std::vector<TorusGrid> members_;  // per subset
  std::vector<std::uint32_t> label_;
  std::vector<double> nearest2_;
  OwnerLists partners_;              // each point is owned by its nearest same-subset point
  MaxTree closest_;                  // -nearest2, for the worst point
  MaxTree widest_;                   // nearest2, bounding every search for affected points
  std::vector<std::uint32_t> lost_;  // scratch: points whose nearest point left
};

}  // namespace fpo::gen
