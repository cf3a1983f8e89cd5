// SPDX-License-Identifier: MIT
// Partitions of a set into k equal subsets: a true partition of the set,
// statistics equal to brute force, greedy's known behaviour, refined beating
// greedy's worst subset without losing its mean, and determinism. Also the
// refined partitioner's building blocks: the labelling's bookkeeping and
// the conflict repair's promise.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>

#include "optimizer/optimize.h"
#include "partition/conflict_repair.h"
#include "partition/neighbour_lists.h"
#include "partition/partition.h"
#include "partition/subset_labelling.h"
#include "support/brute_force.h"
#include "torus/random_points.h"

using namespace fpo::gen;

namespace {

// FPO sets as the generator makes them (default stop rule), each made once.
const PointList& optimized_set(std::uint32_t n, std::uint64_t seed) {
  static std::map<std::pair<std::uint32_t, std::uint64_t>, PointList> cache;
  auto& points = cache[{n, seed}];
  if (points.empty()) points = optimize(uniform_random_points(n, seed), StopRule{}).points;
  return points;
}

const PartitionResult& partition_of(std::uint32_t n, std::uint64_t seed, std::uint32_t k, PartitionMethod method) {
  static std::map<std::tuple<std::uint32_t, std::uint64_t, std::uint32_t, PartitionMethod>, PartitionResult> cache;
  const auto key = std::make_tuple(n, seed, k, method);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, make_partition(optimized_set(n, seed), k, method)).first;
  return it->second;
}

constexpr PartitionMethod kMethods[] = {PartitionMethod::Greedy, PartitionMethod::Refined};

void expect_true_partition(const Permutation& permutation, std::size_t n) {
  ASSERT_EQ(permutation.size(), n);
  std::vector<std::uint32_t> sorted = permutation;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t i = 0; i < n; ++i) ASSERT_EQ(sorted[i], i) << "not every point exactly once";
}

}  // namespace

TEST(PartitionProblem, NamesEveryImpossibleSplit) {
  EXPECT_EQ(partition_problem(1024, 1), "");
  EXPECT_EQ(partition_problem(1024, 16), "");
  EXPECT_EQ(partition_problem(6, 3), "");
  EXPECT_NE(partition_problem(1024, 0).find("at least 1"), std::string::npos);
  EXPECT_NE(partition_problem(1024, 3).find("divide"), std::string::npos);
  EXPECT_NE(partition_problem(16, 32).find("exceed"), std::string::npos);
  EXPECT_NE(partition_problem(16, 16).find("at least 2 points"), std::string::npos);
  EXPECT_THROW(partition_points(optimized_set(256, 0), 3, PartitionMethod::Greedy), std::invalid_argument);
  EXPECT_EQ(parse_partition_method("refined"), PartitionMethod::Refined);
  EXPECT_THROW(parse_partition_method("random"), std::invalid_argument);
}

TEST(Partition, SubsetsAreDisjointEqualSizedAndCoverTheSet) {
  for (const PartitionMethod method : kMethods) {
    for (const std::uint32_t k : {2u, 4u, 8u, 16u})
      expect_true_partition(partition_of(1024, 0, k, method).permutation, 1024);
    expect_true_partition(partition_points(optimized_set(256, 1), 128, method), 256);  // pairs
    expect_true_partition(partition_points(uniform_random_points(6, 3), 3, method), 6);
    expect_true_partition(partition_points(uniform_random_points(64, 3), 1, method), 64);
  }
  // Subset j is positions [j m, (j+1) m): equal sizes by construction, so
  // disjointness and cover are the permutation property checked above.
  EXPECT_EQ(partition_points(optimized_set(256, 1), 1, PartitionMethod::Refined), [] {
    Permutation identity(256);
    std::iota(identity.begin(), identity.end(), 0u);
    return identity;
  }());
}

TEST(Partition, StatisticsEqualBruteForceOnEachSubset) {
  for (const PartitionMethod method : kMethods)
    for (const std::uint32_t k : {2u, 8u}) {
      const PartitionResult& result = partition_of(1024, 0, k, method);
      const std::size_t m = 1024 / k;
      ASSERT_EQ(result.quality.subsets.size(), k);
      double worst = 1e300, sum_min = 0, sum_avg = 0;
      for (std::uint32_t j = 0; j < k; ++j) {
        const PointList subset = subset_points(optimized_set(1024, 0), result.permutation, k, j);
        ASSERT_EQ(subset.size(), m);
        const auto brute = fpo_test::brute_force_quality(&subset.data()->x, m);
        const double d_max = fpo_test::brute_d_max(m);
        const fpo_quality& q = result.quality.subsets[j];
        EXPECT_EQ(q.d_min, brute.d_min);
        EXPECT_NEAR(q.d_avg, brute.d_avg, 1e-15);
        EXPECT_NEAR(q.delta_min, brute.d_min / d_max, 1e-14);
        EXPECT_NEAR(q.delta_avg, brute.d_avg / d_max, 1e-14);
        worst = std::min(worst, q.delta_min);
        sum_min += q.delta_min;
        sum_avg += q.delta_avg;
      }
      EXPECT_EQ(result.quality.delta_min_min, worst);
      EXPECT_NEAR(result.quality.delta_min_mean, sum_min / k, 1e-14);
      EXPECT_NEAR(result.quality.delta_avg_mean, sum_avg / k, 1e-14);
    }
}

// The paper's observation: the optimized subsets are good, the remainder
// keeps nearest-neighbour pairs of the set, so its delta is near 0.93 / sqrt(k).
TEST(Partition, GreedyOptimizesEverySubsetButTheRemainder) {
  for (const std::uint32_t k : {4u, 8u, 16u}) {
    const PartitionQuality& q = partition_of(1024, 0, k, PartitionMethod::Greedy).quality;
    for (std::uint32_t j = 0; j + 1 < k; ++j) EXPECT_GT(q.subsets[j].delta_min, 0.55) << "k=" << k << " j=" << j;
    EXPECT_EQ(q.delta_min_min, q.subsets.back().delta_min) << "k=" << k;
    EXPECT_LT(q.delta_min_min, 1.0 / std::sqrt(k)) << "k=" << k;
  }
}

TEST(Partition, RefinedRaisesTheWorstSubsetAboveGreedyKeepingTheMean) {
  for (const std::uint64_t seed : {0u, 1u})
    for (const std::uint32_t k : {4u, 8u, 16u}) {
      const PartitionQuality& greedy = partition_of(1024, seed, k, PartitionMethod::Greedy).quality;
      const PartitionQuality& refined = partition_of(1024, seed, k, PartitionMethod::Refined).quality;
      EXPECT_GT(refined.delta_min_min, greedy.delta_min_min) << "k=" << k << " seed=" << seed;
      EXPECT_GE(refined.delta_avg_mean, greedy.delta_avg_mean) << "k=" << k << " seed=" << seed;
      // The refined targets stated for n = 4096 hold at n = 1024 too: subset delta_X >= 0.55 at k = 4, >= 0.5 beyond.
      EXPECT_GE(refined.delta_min_min, k == 4 ? 0.55 : 0.5) << "k=" << k << " seed=" << seed;
    }
}

TEST(Partition, SameInputSamePartitionOtherInputOther) {
  for (const PartitionMethod method : kMethods) {
    const PointList copy = optimized_set(1024, 0);
    EXPECT_EQ(partition_points(copy, 8, method), partition_of(1024, 0, 8, method).permutation);
    EXPECT_NE(partition_of(1024, 1, 8, method).permutation, partition_of(1024, 0, 8, method).permutation);
  }
}

TEST(SubsetLabelling, KeepsNearestNeighboursExactAndPredictsSwapGains) {
  const PointList& points = optimized_set(256, 2);
  const std::uint32_t k = 4;
  std::vector<std::uint32_t> labels(points.size());
  for (std::uint32_t i = 0; i < labels.size(); ++i) labels[i] = i % k;
  SubsetLabelling state(points, k, labels);
  for (std::uint32_t round = 0; round < 200; ++round) {
    const std::uint32_t p = (round * 37u) % 256u, r = (round * 101u + 7u) % 256u;
    if (state.label(p) == state.label(r)) continue;
    const double before = state.sum_nearest();
    const double predicted = state.swap_gain(p, r, 0.0);
    state.swap(p, r);
    EXPECT_NEAR(state.sum_nearest() - before, predicted, 1e-12) << "round " << round;
  }
  double worst = 1e300;
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    double nearest = 1e300;
    for (std::uint32_t j = 0; j < points.size(); ++j)
      if (j != i && state.label(j) == state.label(i))
        nearest = std::min(nearest, fpo_test::torus_distance2(points[i].x, points[i].y, points[j].x, points[j].y));
    ASSERT_EQ(state.nearest2(i), nearest) << "point " << i;
    worst = std::min(worst, nearest);
  }
  EXPECT_EQ(state.worst2(), worst);
  // A floor that a swap would break makes its gain -infinity.
  EXPECT_EQ(state.swap_gain(0, 1, 1.0), -std::numeric_limits<double>::infinity());
}

TEST(SubsetLabelling, NeighbourListsGiveBitIdenticalAnswers) {
  // The lists answer nearest-member queries and stand in for grid walks
  // that find at most one point; every answer, sum and bookkeeping order
  // must stay exactly what the grid alone gives. Short lists (and a reach
  // beyond them) exercise the grid fallbacks too.
  const PointList& points = optimized_set(256, 1);
  for (const std::uint32_t k : {2u, 4u, 8u}) {
    const double spacing = fpo_d_max(256 / k);
    for (const double list_radius : {0.5 * spacing, 1.0 * spacing, 1.5 * spacing}) {
      const NeighbourLists near(points, list_radius);
      const Permutation greedy = partition_points(points, k, PartitionMethod::Greedy);
      std::vector<std::uint32_t> labels(points.size());
      for (std::size_t position = 0; position < greedy.size(); ++position)
        labels[greedy[position]] = static_cast<std::uint32_t>(position / (256 / k));
      SubsetLabelling plain(points, k, labels), listed(points, k, labels, &near);
      for (std::uint32_t round = 0; round < 300; ++round) {
        const std::uint32_t p = (round * 37u + k) % 256u;
        for (std::uint32_t j = 0; j < k; ++j) ASSERT_EQ(plain.nearest_member(j, p), listed.nearest_member(j, p));
        std::uint32_t best_r = kNoPoint;
        double best_gain = 0;
        for (std::uint32_t j = 0; j < k; ++j) {
          if (j == plain.label(p)) continue;
          const std::uint32_t r = plain.nearest_member(j, p);
          const double gain = plain.swap_gain(p, r, 0.0);
          ASSERT_EQ(gain, listed.swap_gain(p, r, 0.0)) << "k " << k << " round " << round;
          // With a bar: the exact gain when above it, else anything at most it.
          for (const double bar : {gain - 1e-3, gain, gain + 1e-3, 0.0})
            for (const SubsetLabelling* state : {&plain, &listed}) {
              const double got = state->swap_gain(p, r, 0.0, bar);
              if (gain > bar)
                ASSERT_EQ(got, gain);
              else
                ASSERT_LE(got, bar);
            }
          if (best_r == kNoPoint || gain > best_gain) {
            best_gain = gain;
            best_r = r;
          }
        }
        plain.swap(p, best_r);
        listed.swap(p, best_r);
        ASSERT_EQ(plain.worst2(), listed.worst2());
        ASSERT_EQ(plain.sum_nearest(), listed.sum_nearest());
      }
      for (std::uint32_t i = 0; i < points.size(); ++i) ASSERT_EQ(plain.nearest2(i), listed.nearest2(i));
    }
  }
}

TEST(ConflictRepair, SuccessMeansNoSubsetPairCloserThanTheThreshold) {
  const PointList& points = optimized_set(1024, 0);
  const std::uint32_t k = 8;
  const Permutation greedy = partition_points(points, k, PartitionMethod::Greedy);
  std::vector<std::uint32_t> labels(points.size());
  for (std::size_t position = 0; position < greedy.size(); ++position)
    labels[greedy[position]] = static_cast<std::uint32_t>(position / 128);
  SubsetLabelling state(points, k, labels);
  const double d_max = fpo_d_max(128);
  const NeighbourLists near(points, 1.5 * d_max);
  const double threshold = 0.5 * d_max;
  ASSERT_TRUE(repair_conflicts(state, near, threshold * threshold, 1.5 * d_max, 5 * points.size()));
  std::vector<std::uint32_t> sizes(k, 0);
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    ++sizes[state.label(i)];
    for (std::uint32_t j = i + 1; j < points.size(); ++j) {
      if (state.label(i) != state.label(j)) continue;
      ASSERT_GE(fpo_test::torus_distance2(points[i].x, points[i].y, points[j].x, points[j].y), threshold * threshold);
    }
  }
  EXPECT_EQ(sizes, std::vector<std::uint32_t>(k, 128)) << "swaps keep the sizes";
}
