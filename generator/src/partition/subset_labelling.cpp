// SPDX-License-Identifier: GPL-3.0-or-later
#include "partition/subset_labelling.h"

#include <limits>
#include <utility>

namespace fpo::gen {

SubsetLabelling::SubsetLabelling(const PointList& points, std::uint32_t k, std::vector<std::uint32_t> labels,
                                 const NeighbourLists* near)
    : points_(points),
      near_(near),
      label_(std::move(labels)),
      nearest2_(points.size()),
      partners_(points.size()),
      closest_(points.size()),
      widest_(points.size()),
      lonely_at_(points.size(), kNoPoint) {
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

double SubsetLabelling::swap_gain(std::uint32_t p, std::uint32_t r, double floor2, double bar) const {
  const std::uint32_t a = label_[p], b = label_[r];
  const double p_in_b = nearest_in(b, p, r).distance2;
  const double r_in_a = nearest_in(a, r, p).distance2;
  if (p_in_b < floor2 || r_in_a < floor2) return -std::numeric_limits<double>::infinity();
  const double base = std::sqrt(p_in_b) - std::sqrt(nearest2_[p]) + std::sqrt(r_in_a) - std::sqrt(nearest2_[r]);
  // A first, cheap bound (see below why bounds hold): a point that looks
  // again finds at most the entering point's distance.
  if (bar > -std::numeric_limits<double>::infinity()) {
    double bound = base;
    for (const auto& [leaving, entering] : {std::pair{p, r}, std::pair{r, p}})
      partners_.for_each_owned(leaving, [&](std::uint32_t x) {
        if (x != entering) bound += std::sqrt(torus_distance2(points_[x], points_[entering])) - std::sqrt(nearest2_[x]);
      });
    if (bound <= bar) return bound;
  }
  // In each subset one point leaves and one enters: the points the leaving
  // one was nearest to look again (`again_`, per subset in owner list order),
  // and nearby points may find the new one nearer (`takers`, never a gain).
  auto look_again = [&](std::uint32_t leaving, std::uint32_t entering, std::uint32_t j) {
    partners_.for_each_owned(leaving, [&](std::uint32_t x) {
      if (x == entering) return;
      const double again =
          std::min(nearest_in(j, x, leaving).distance2, torus_distance2(points_[x], points_[entering]));
      again_.push_back(std::sqrt(again) - std::sqrt(nearest2_[x]));
    });
  };
  again_.clear();
  look_again(p, r, a);
  const std::size_t of_a = again_.size();
  look_again(r, p, b);
  // The gain is the sum, in this order, of base, the terms of a, the takers
  // of a, the terms of b and the takers of b. Rounding is monotonic, so
  // leaving out the takers' terms (all <= 0) bounds it from above, and so
  // does raising a term: when a bound is at most bar, the rest need not be
  // found.
  double gain = base;
  for (const double term : again_) gain += term;
  if (gain <= bar) return gain;
  // Nobody's nearest point lies beyond the widest gap.
  const double reach = std::sqrt(widest_.top_value());
  auto takers = [&](std::uint32_t leaving, std::uint32_t entering, std::uint32_t j) {
    for_each_taker(
        j, entering, reach,
        [&](std::uint32_t x, double d2) { return x != leaving && partners_.owner(x) != leaving && d2 < nearest2_[x]; },
        [&](std::uint32_t x, double d2) { gain += std::sqrt(d2) - std::sqrt(nearest2_[x]); });
  };
  gain = base;
  for (std::size_t t = 0; t < of_a; ++t) gain += again_[t];
  takers(p, r, a);
  for (std::size_t t = of_a; t < again_.size(); ++t) gain += again_[t];
  takers(r, p, b);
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
  if (near_ == nullptr) return;
  const bool lonely = d2 > near_->radius2();
  if (lonely == (lonely_at_[x] != kNoPoint)) return;
  if (lonely) {
    lonely_at_[x] = static_cast<std::uint32_t>(lonely_.size());
    lonely_.push_back(x);
  } else {
    const std::uint32_t last = lonely_.back();
    lonely_[lonely_at_[x]] = last;
    lonely_at_[last] = lonely_at_[x];
    lonely_.pop_back();
    lonely_at_[x] = kNoPoint;
  }
}

}  // namespace fpo::gen
