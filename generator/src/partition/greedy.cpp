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
#include "partition/owner_lists.h"
#include "partition/partition.h"
#include "torus/point_grid.h"

namespace fpo::gen {

namespace {

// A guard only: on converged FPO sets a subset settles in under ten passes.
constexpr int kMaxPasses = 1000;

class GreedyPartitioner {
 public:
  GreedyPartitioner(const PointList& points, std::uint32_t k)
      : points_(points),
        m_(points.size() / k),
        pool_(points, points.size()),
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
    const double own_gap = subset_->nearest(points_[s], s).distance2;
    if (own_gap < gap_.top_value()) return false;
    bool returns = true;
    owners_.for_each_owned(s,
                           [&](std::uint32_t x) { returns = returns && subset_->any_within(points_[x], own_gap, s); });
    return returns;
  }

  // Moves candidate c, the farthest one, into the subset: only candidates
  // closer to c than that distance can have c as their new nearest point.
  void add(std::uint32_t c) {
    const double radius = std::sqrt(gap_.value(c));
    pool_.erase(c);
    owners_.release(c);
    gap_.set(c, MaxTree::kAbsent);
    subset_->insert(c);
    pool_.for_each_near(points_[c], radius, [&](std::uint32_t x, double d2) {
      if (d2 < gap_.value(x) || (d2 == gap_.value(x) && c < owners_.owner(x))) {
        gap_.set(x, d2);
        owners_.assign(x, c);
      }
    });
  }

  // Moves subset point s back to the candidates. Its candidates lie within
  // the largest gap of it, so their new owners lie within a few times that:
  // those subset points are gathered once and searched for each of them.
  void remove(std::uint32_t s) {
    const double reach = 3 * std::sqrt(std::max(0.0, gap_.top_value()));
    subset_->erase(s);
    near_.clear();
    subset_->for_each_near(points_[s], reach, [&](std::uint32_t i, double) { near_.push_back(i); });
    orphans_.clear();
    owners_.release_all(s, orphans_);
    for (const std::uint32_t x : orphans_) rehome(x, reach - std::sqrt(torus_distance2(points_[x], points_[s])));
    pool_.insert(s);
    rehome(s, reach);
  }

  // Gives candidate x its nearest subset point, from near_ when that is
  // provably right (every subset point within `sure` of x is in near_).
  void rehome(std::uint32_t x, double sure) {
    NearestMember best;
    for (const std::uint32_t i : near_) {
      const double d2 = torus_distance2(points_[x], points_[i]);
      if (d2 < best.distance2 || (d2 == best.distance2 && i < best.index)) best = {i, d2};
    }
    if (!(sure > 0 && best.distance2 <= sure * sure)) best = subset_->nearest(points_[x]);
    gap_.set(x, best.distance2);
    owners_.assign(x, best.index);
  }

  const PointList& points_;
  std::size_t m_;
  TorusGrid pool_;  // the candidates: pool points outside the current subset
  TorusGrid* subset_ = nullptr;
  MaxTree gap_;                                // each candidate's squared distance to its owner
  OwnerLists owners_;                          // each candidate's nearest subset point
  std::vector<std::uint32_t> near_, orphans_;  // scratch
};

}  // namespace

Permutation partition_greedy(const PointList& points, std::uint32_t k) {
  GreedyPartitioner partitioner(points, k);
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
