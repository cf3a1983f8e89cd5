// SPDX-License-Identifier: GPL-3.0-or-later
#include "partition/subset_labelling.h"

#include <limits>

namespace fpo::gen {

SubsetLabelling::SubsetLabelling(const PointList& points, std::uint32_t k, std::vector<std::uint32_t> labels,
                                 const NeighbourLists* near)
    : points_(points),
      near_(near),
      label_(std::move(labels)),
      nearest2_(points.size()),
      partners_(points.size()),
      closest_(points.size()),
      widest_(points.size()) {
  for (std::uint32_t j = 0; j < k; ++j) members_.emplace_back(points, points.size() / k);
  for (std::uint32_t i = 0; i < points.size(); ++i) members_[label_[i]].insert(i);
  for (std::uint32_t i = 0; i < points.size(); ++i) find_nearest(i);
}

double SubsetLabelling::sum_nearest() const {
  double sum = 0;
  for (const double d2 : nearest2_) sum += std::sqrt(d2);
  return sum;
}

std::uint32_t SubsetLabelling::nearest_member(std::uint32_t j, std::uint32_t e) const { return nearest_in(j, e).index; }

double SubsetLabelling::swap_gain(std::uint32_t p, std::uint32_t r, double floor2) const {
  const std::uint32_t a = label_[p], b = label_[r];
  const double p_in_b = nearest_in(b, p, r).distance2;
  const double r_in_a = nearest_in(a, r, p).distance2;
  if (p_in_b < floor2 || r_in_a < floor2) return -std::numeric_limits<double>::infinity();
  double gain = std::sqrt(p_in_b) - std::sqrt(nearest2_[p]) + std::sqrt(r_in_a) - std::sqrt(nearest2_[r]);
  // In each subset one point leaves and one enters: the points the leaving
  // one was nearest to look again, and nearby points may find the new one
  // nearer. Nobody's nearest point lies beyond the widest gap.
  const double reach = std::sqrt(widest_.top_value());
  auto subset_change = [&](std::uint32_t leaving, std::uint32_t entering, std::uint32_t j) {
    partners_.for_each_owned(leaving, [&](std::uint32_t x) {
      if (x == entering) return;
      const double again =
          std::min(nearest_in(j, x, leaving).distance2, torus_distance2(points_[x], points_[entering]));
      gain += std::sqrt(again) - std::sqrt(nearest2_[x]);
    });
    for_each_taker(
        j, entering, reach,
        [&](std::uint32_t x, double d2) { return x != leaving && partners_.owner(x) != leaving && d2 < nearest2_[x]; },
        [&](std::uint32_t x, double d2) { gain += std::sqrt(d2) - std::sqrt(nearest2_[x]); });
  };
  subset_change(p, r, a);
  subset_change(r, p, b);
  return gain;
}

void SubsetLabelling::swap(std::uint32_t p, std::uint32_t r) {
  const std::uint32_t a = label_[p], b = label_[r];
  members_[a].erase(p);
  members_[b].erase(r);
  members_[a].insert(r);
  members_[b].insert(p);
  label_[p] = b;
  label_[r] = a;
  lost_.clear();
  partners_.release_all(p, lost_);
  partners_.release_all(r, lost_);
  lost_.push_back(p);
  lost_.push_back(r);
  for (const std::uint32_t x : lost_) find_nearest(x);
  offer(p);
  offer(r);
}

NearestMember SubsetLabelling::nearest_in(std::uint32_t j, std::uint32_t e, std::uint32_t skip) const {
  // A listed member is the nearest one: every unlisted point lies farther.
  if (near_ != nullptr)
    for (const auto& neighbour : near_->of(e))
      if (label_[neighbour.index] == j && neighbour.index != skip) return {neighbour.index, neighbour.distance2};
  return members_[j].nearest(points_[e], e, skip);
}

void SubsetLabelling::find_nearest(std::uint32_t x) {
  const NearestMember best = nearest_in(label_[x], x);
  set_nearest(x, best.distance2, best.index);
}

// Point c is new in its subset: it becomes the nearest point of the members
// closer to it than to their current nearest (ties to the lower index).
void SubsetLabelling::offer(std::uint32_t c) {
  const double reach = std::sqrt(widest_.top_value());
  for_each_taker(
      label_[c], c, reach,
      [&](std::uint32_t x, double d2) { return d2 < nearest2_[x] || (d2 == nearest2_[x] && c < partners_.owner(x)); },
      [&](std::uint32_t x, double d2) { set_nearest(x, d2, c); });
}

void SubsetLabelling::set_nearest(std::uint32_t x, double d2, std::uint32_t partner) {
  nearest2_[x] = d2;
  closest_.set(x, -d2);
  widest_.set(x, d2);
  partners_.assign(x, partner);
}

}  // namespace fpo::gen
