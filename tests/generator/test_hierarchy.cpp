// SPDX-License-Identifier: MIT
// Hierarchical partitions: every aligned block of every level is a subset of
// the set (the order is a permutation), the stored level statistics equal a
// fresh measurement, each level's worst block is better spaced than random
// subsets of the same size reach, the order is deterministic, bad sizes are
// refused, and the store keeps a hierarchy bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "optimizer/optimize.h"
#include "partition/hierarchy.h"
#include "store/hierarchy_records.h"
#include "support/test_helpers.h"
#include "torus/random_points.h"

using namespace fpo::gen;

namespace {

const PointList& optimized_set(std::uint32_t n, std::uint64_t seed) {
  static std::map<std::pair<std::uint32_t, std::uint64_t>, PointList> cache;
  auto& points = cache[{n, seed}];
  if (points.empty()) points = optimize(uniform_random_points(n, seed), StopRule{}).points;
  return points;
}

// The best worst-block delta_X that any of `trials` random orders reaches at
// blocks of `block` points: what chance alone gives.
double best_random_worst(const PointList& points, std::uint32_t block, int trials) {
  std::mt19937_64 rng(7);
  Permutation order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
  double best = 0;
  for (int t = 0; t < trials; ++t) {
    std::shuffle(order.begin(), order.end(), rng);
    const auto blocks = static_cast<std::uint32_t>(points.size() / block);
    best = std::max(best, measure_partition(points, order, blocks).delta_min_min);
  }
  return best;
}

}  // namespace

TEST(HierarchyProblem, NamesEveryImpossibleShape) {
  EXPECT_EQ(hierarchy_problem(64 * 4, 8, 4), "");
  EXPECT_EQ(hierarchy_problem(16, 4, 1), "");
  EXPECT_NE(hierarchy_problem(255, 8, 4).find("tile^2 * spp = 256"), std::string::npos);
  EXPECT_NE(hierarchy_problem(36 * 4, 6, 4).find("power of two"), std::string::npos);
  EXPECT_NE(hierarchy_problem(4, 1, 4).find("power of two"), std::string::npos);
  EXPECT_NE(hierarchy_problem(0, 8, 0).find("spp"), std::string::npos);
  EXPECT_THROW(hierarchy_order(optimized_set(256, 0), 8, 2, PartitionMethod::Greedy), std::invalid_argument);
}

TEST(Hierarchy, EveryAlignedBlockIsASubsetAndTheOrderAPermutation) {
  for (const auto& [tile, spp] : {std::pair<std::uint32_t, std::uint32_t>{8, 4}, {8, 1}, {4, 2}}) {
    const PointList& points = optimized_set(tile * tile * spp, 1);
    const Permutation order = hierarchy_order(points, tile, spp, PartitionMethod::Greedy);
    Permutation sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (std::uint32_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], i) << tile << "x" << tile << " spp " << spp;
    // A block of a level is the union of its 4 children: positions nest.
    const std::vector<HierarchyLevel> levels = measure_hierarchy(points, order, tile, spp);
    ASSERT_FALSE(levels.empty());
    EXPECT_EQ(levels.back().blocks, 1u);
    EXPECT_EQ(levels.back().block_points, points.size());
    for (const HierarchyLevel& l : levels) EXPECT_EQ(std::uint64_t{l.blocks} * l.block_points, points.size());
  }
}

TEST(Hierarchy, EachLevelIsBetterSpacedThanRandomSubsets) {
  const std::uint32_t tile = 8, spp = 4;
  const PointList& points = optimized_set(tile * tile * spp, 2);
  const Hierarchy h = make_hierarchy(points, tile, spp, PartitionMethod::Greedy);
  ASSERT_EQ(h.levels.size(), 4u);  // blocks of 4, 16, 64, 256 points
  for (const HierarchyLevel& l : h.levels) {
    if (l.blocks == 1) continue;  // the set itself
    const double chance = best_random_worst(points, l.block_points, 20);
    EXPECT_GT(l.delta_min_worst, chance) << "level " << l.level;
    EXPECT_GT(l.delta_min_mean, l.delta_min_worst - 1e-12);
  }
  // The whole set keeps its own spacing.
  EXPECT_NEAR(h.levels.back().delta_min_worst, measure_quality(points).delta_min, 1e-12);
}

TEST(Hierarchy, IsDeterministic) {
  const PointList& points = optimized_set(64, 3);
  EXPECT_EQ(hierarchy_order(points, 4, 4, PartitionMethod::Refined),
            hierarchy_order(points, 4, 4, PartitionMethod::Refined));
}

TEST(HierarchyStore, RoundTripsBitForBit) {
  fpo_test::TempDir dir;
  Store store = Store::open(dir.file("s.fpo"), Store::Mode::CreateOrOpen);
  SetRecord set;
  set.method = "fpo-global";
  set.n = 64;
  set.seed = 3;
  set.params = "{}";
  set.generator_version = "test";
  set.stop_reason = "converged";
  set.points = optimized_set(64, 3);
  set.quality = measure_quality(set.points);
  const std::int64_t id = store.insert(set);
  ASSERT_GT(id, 0);
  const HierarchyRecord made =
      hierarchy_record(id, make_hierarchy(set.points, 4, 4, PartitionMethod::Greedy), PartitionMethod::Greedy);
  EXPECT_TRUE(insert_hierarchy(store, made));
  EXPECT_FALSE(insert_hierarchy(store, made)) << "a stored hierarchy is written once";
  EXPECT_TRUE(contains_hierarchy(store, id, 4, 4, "greedy", "{}"));
  EXPECT_FALSE(contains_hierarchy(store, id, 2, 16, "greedy", "{}"));
  const auto back = find_hierarchy(store, id, 4, 4, "");
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->hierarchy.permutation, made.hierarchy.permutation);
  ASSERT_EQ(back->hierarchy.levels.size(), made.hierarchy.levels.size());
  for (std::size_t i = 0; i < made.hierarchy.levels.size(); ++i) {
    EXPECT_EQ(back->hierarchy.levels[i].level, made.hierarchy.levels[i].level);
    EXPECT_EQ(back->hierarchy.levels[i].delta_min_worst, made.hierarchy.levels[i].delta_min_worst);
    EXPECT_EQ(back->hierarchy.levels[i].delta_avg_mean, made.hierarchy.levels[i].delta_avg_mean);
  }
  EXPECT_FALSE(find_hierarchy(store, id, 4, 4, "refined").has_value());
  // A hierarchy of another shape does not fit the set.
  HierarchyRecord wrong = made;
  wrong.hierarchy.tile = 2;
  wrong.hierarchy.spp = 2;
  EXPECT_THROW(insert_hierarchy(store, wrong), StoreError);
}
