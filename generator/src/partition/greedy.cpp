// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's greedy partitioner: discrete farthest-point optimization of one
// subset at a time, over the pool of points no earlier subset took.
//
// A subset starts by farthest-point sampling of the pool: the pool's lowest
// index (partition_points hands the points over in Hilbert order, so this is
// a deterministic spatial choice), then repeatedly the pool point farthest
// from the subset so far. Passes then visit the subset's points in order;
// each is removed and replaced by the pool point farthest from the rest of
// the subset, itself included and kept on ties (so a pass of ties changes
// nothing), until a pass changes nothing. The last subset is what remains.
//
// Every candidate (pool point outside the subset) is owned by its nearest
// subset point; a max-tree over the candidates' squared distances to their
// owners yields the farthest candidate, and a removal re-homes exactly the
// candidates the removed point owned.
#include <algorithm>
#include <cmath>
#include <limits>

#include "partition/max_tree.h"
#include "partition/neighbour_lists.h"
#include "partition/owner_lists.h"
#include "partition/partition.h"
#include "torus/point_grid.h"

namespace fpo::gen {

namespace {

// A guard only: on converged FPO sets a subset settles in under ten passes.
constexpr int kMaxPasses = 1000;

class GreedyPartitioner {
 public:
  GreedyPartitioner(const PointList& points, std::uint32_t k, const NeighbourLists* near)
      : points_(points),
        near_(near),
        m_(points.size() / k),
        pool_(points, points.size()),
        candidate_(points.size(), 1),
        in_subset_(points.size(), 0),
        gap_(points.size()),
        owners_(points.size()) {
    for (std::uint32_t i = 0; i < points.size(); ++i) pool_.insert(i);
  }

  // Takes the next subset out of the pool.
  std::vector<std::uint32_t> take_subset() {
    TorusGrid subset(points_, m_);
    subset_ = &subset;
    std::uint32_t first = kNoPoint;
    pool_.for_each([&](std::uint32_t i) {
      first = std::min(first, i);
      gap_.set(i, std::numeric_limits<double>::infinity());
      owners_.release(i);
    });
    std::vector<std::uint32_t> members{first};
    add(first);
    while (members.size() < m_) {
      members.push_back(gap_.top());
      add(members.back());
    }
    for (int pass = 0; pass < kMaxPasses; ++pass) {
      bool changed = false;
      for (std::uint32_t& slot : members) {
        if (would_return(slot)) continue;
        const std::uint32_t removed = slot;
        remove(removed);
        slot = gap_.value(removed) >= gap_.top_value() ? removed : gap_.top();
        add(slot);
        changed = changed || slot != removed;
      }
      if (!changed) break;
    }
    for (const std::uint32_t s : members) in_subset_[s] = 0;
    subset_ = nullptr;
    return members;
  }

  std::vector<std::uint32_t> remaining() const {
    std::vector<std::uint32_t> rest;
    pool_.for_each([&](std::uint32_t i) { rest.push_back(i); });
    return rest;
  }

 private:
  // Whether subset point s, removed, would be its own replacement: it is as
  // far from the rest of the subset as any candidate, its own candidates
  // included once they lose it. Then removing it changes nothing: skipped.
  bool would_return(std::uint32_t s) const {
    const double own_gap = subset_nearest(s, s).distance2;
    if (own_gap < gap_.top_value()) return false;
    bool returns = true;
    owners_.for_each_owned(s, [&](std::uint32_t x) { returns = returns && subset_any_within(x, own_gap, s); });
    return returns;
  }

  // The subset point nearest to point x other than `skip` (ties to the lower
  // index), from x's list when a subset point is listed, else the grid's.
  NearestMember subset_nearest(std::uint32_t x, std::uint32_t skip) const {
    if (near_ != nullptr)
      for (const auto& neighbour : near_->of(x))
        if (in_subset_[neighbour.index] && neighbour.index != skip) return {neighbour.index, neighbour.distance2};
    return subset_->nearest(points_[x], skip);
  }

  // Whether a subset point other than `skip` lies within sqrt(radius2) of x.
  bool subset_any_within(std::uint32_t x, double radius2, std::uint32_t skip) const {
    if (near_ == nullptr || radius2 > near_->radius2()) return subset_->any_within(points_[x], radius2, skip);
    for (const auto& neighbour : near_->of(x)) {
      if (!(neighbour.distance2 <= radius2)) break;
      if (in_subset_[neighbour.index] && neighbour.index != skip) return true;
    }
    return false;
  }

  // Moves candidate c, the farthest one, into the subset: only candidates
  // closer to c than that distance can have c as their new nearest point.
  // (The order of the candidates visited does not matter: no choice of the
  // partitioner depends on the order of an owner's list.)
  void add(std::uint32_t c) {
    const double radius = std::sqrt(gap_.value(c));
    pool_.erase(c);
    candidate_[c] = 0;
    owners_.release(c);
    gap_.set(c, MaxTree::kAbsent);
    subset_->insert(c);
    in_subset_[c] = 1;
    auto offer = [&](std::uint32_t x, double d2) {
      if (d2 < gap_.value(x) || (d2 == gap_.value(x) && c < owners_.owner(x))) {
        gap_.set(x, d2);
        owners_.assign(x, c);
      }
    };
    const double radius2 = radius * radius;  // as for_each_near bounds it
    if (near_ == nullptr || radius2 > near_->radius2()) {
      pool_.for_each_near(points_[c], radius, offer);
      return;
    }
    for (const auto& neighbour : near_->of(c)) {
      if (!(neighbour.distance2 <= radius2)) break;
      if (candidate_[neighbour.index]) offer(neighbour.index, neighbour.distance2);
    }
  }

  // Moves subset point s back to the candidates. Its candidates lie within
  // the largest gap of it, so their new owners lie within a few times that:
  // those subset points are gathered once and searched for each of them.
  void remove(std::uint32_t s) {
    const double reach = 3 * std::sqrt(std::max(0.0, gap_.top_value()));
    subset_->erase(s);
    in_subset_[s] = 0;
    close_.clear();
    subset_->for_each_near(points_[s], reach, [&](std::uint32_t i, double) { close_.push_back(i); });
    orphans_.clear();
    owners_.release_all(s, orphans_);
    for (const std::uint32_t x : orphans_) rehome(x, reach - std::sqrt(torus_distance2(points_[x], points_[s])));
    pool_.insert(s);
    candidate_[s] = 1;
    rehome(s, reach);
  }

  // Gives candidate x its nearest subset point, from close_ when that is
  // provably right (every subset point within `sure` of x is in close_).
  void rehome(std::uint32_t x, double sure) {
    NearestMember best;
    for (const std::uint32_t i : close_) {
      const double d2 = torus_distance2(points_[x], points_[i]);
      if (d2 < best.distance2 || (d2 == best.distance2 && i < best.index)) best = {i, d2};
    }
    if (!(sure > 0 && best.distance2 <= sure * sure)) best = subset_nearest(x, kNoPoint);
    gap_.set(x, best.distance2);
    owners_.assign(x, best.index);
  }

  const PointList& points_;
  const NeighbourLists* near_;  // optional
  std::size_t m_;
  TorusGrid pool_;  // the candidates: pool points outside the current subset
  TorusGrid* subset_ = nullptr;
  std::vector<char> candidate_, in_subset_;     // pool_'s and *subset_'s members
  MaxTree gap_;                                 // each candidate's squared distance to its owner
  OwnerLists owners_;                           // each candidate's nearest subset point
  std::vector<std::uint32_t> close_, orphans_;  // scratch
};

}  // namespace

Permutation partition_greedy(const PointList& points, std::uint32_t k) { return partition_greedy(points, k, nullptr); }

Permutation partition_greedy(const PointList& points, std::uint32_t k, const NeighbourLists* near) {
  GreedyPartitioner partitioner(points, k, near);
  Permutation permutation;
  permutation.reserve(points.size());
  for (std::uint32_t j = 0; j + 1 < k; ++j) {
    const auto subset = partitioner.take_subset();
    permutation.insert(permutation.end(), subset.begin(), subset.end());
  }
  const auto rest = partitioner.remaining();
  permutation.insert(permutation.end(), rest.begin(), rest.end());
  return permutation;
}

}  // namespace fpo::gen
