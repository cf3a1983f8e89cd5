// SPDX-License-Identifier: MIT
// The partitioners' search structures against brute force: the torus grid's
// nearest, radius and count queries over a changing membership, the
// neighbour lists, the max-tree's winner, and the owner lists.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "partition/max_tree.h"
#include "partition/neighbour_lists.h"
#include "partition/owner_lists.h"
#include "support/brute_force.h"
#include "torus/point_grid.h"
#include "torus/random_points.h"

using namespace fpo::gen;

namespace {

double brute_distance2(const Point2& a, const Point2& b) { return fpo_test::torus_distance2(a.x, a.y, b.x, b.y); }

}  // namespace

TEST(TorusGrid, QueriesMatchBruteForceWhileMembersComeAndGo) {
  const PointList points = uniform_random_points(600, 7);
  for (const std::size_t sizing : {std::size_t{1}, std::size_t{40}, std::size_t{600}}) {
    TorusGrid grid(points, sizing);
    std::set<std::uint32_t> members;
    for (std::uint32_t i = 0; i < points.size(); i += 3) {
      grid.insert(i);
      members.insert(i);
    }
    for (std::uint32_t i = 0; i < points.size(); i += 9) {
      grid.erase(i);
      members.erase(i);
    }
    ASSERT_EQ(grid.size(), members.size());
    const PointList queries = uniform_random_points(50, 8);
    for (const Point2& q : queries) {
      const std::uint32_t skip = *members.begin(), skip_too = *members.rbegin();
      NearestMember expected;
      for (const std::uint32_t i : members) {
        const double d2 = brute_distance2(q, points[i]);
        if (i != skip && i != skip_too && d2 < expected.distance2) expected = {i, d2};
      }
      const NearestMember got = grid.nearest(q, skip, skip_too);
      EXPECT_EQ(got.index, expected.index) << "sizing " << sizing;
      EXPECT_EQ(got.distance2, expected.distance2);

      for (const double radius : {0.0, 0.03, 0.2, 0.7}) {
        std::set<std::uint32_t> within, visited;
        std::uint32_t closer = 0;
        for (const std::uint32_t i : members) {
          const double d2 = brute_distance2(q, points[i]);
          if (d2 <= radius * radius) within.insert(i);
          if (i != skip && d2 < radius * radius) ++closer;
        }
        grid.for_each_near(q, radius, [&](std::uint32_t i, double d2) {
          EXPECT_EQ(d2, brute_distance2(q, points[i]));
          EXPECT_TRUE(visited.insert(i).second) << "visited twice";
        });
        EXPECT_EQ(visited, within) << "radius " << radius << " sizing " << sizing;
        EXPECT_EQ(grid.count_closer(q, radius * radius, skip), closer);
        EXPECT_EQ(grid.any_within(q, radius * radius, kNoPoint), !within.empty());
      }
    }
  }
}

TEST(TorusGrid, VisitRanksAndCellOrderGiveTheWalksOrder) {
  const PointList points = uniform_random_points(500, 11);
  for (const std::size_t sizing : {std::size_t{4}, std::size_t{60}, std::size_t{500}}) {
    TorusGrid grid(points, sizing);
    for (std::uint32_t i = 0; i < points.size(); ++i) grid.insert(i);
    for (std::uint32_t i = 0; i < points.size(); i += 7) grid.erase(i);  // cells reordered by erasing
    for (const Point2& q : uniform_random_points(30, 12))
      for (const double radius : {0.02, 0.09, 0.3, 0.6}) {
        std::vector<std::uint32_t> walk;
        grid.for_each_near(q, radius, [&](std::uint32_t i, double) { walk.push_back(i); });
        // Rebuilt from ranks and each cell's own order.
        std::vector<std::pair<std::size_t, std::size_t>> keys;  // (rank, place in cell)
        for (const std::uint32_t i : walk) {
          std::size_t place = 0, at = 0;
          grid.for_each_in_cell(points[i], [&](std::uint32_t x) {
            if (x == i) place = at;
            ++at;
          });
          keys.emplace_back(grid.visit_rank(q, radius, points[i]), place);
        }
        EXPECT_TRUE(std::is_sorted(keys.begin(), keys.end())) << "sizing " << sizing << " radius " << radius;
      }
  }
}

TEST(TorusGrid, EmptyGridHasNoNearestMember) {
  const PointList points = uniform_random_points(10, 1);
  const TorusGrid grid(points, 10);
  EXPECT_EQ(grid.nearest({0.5, 0.5}).index, kNoPoint);
}

TEST(NeighbourLists, HoldEveryPointWithinTheRadiusNearestFirstTiesToTheLowestIndex) {
  PointList points = uniform_random_points(400, 3);
  // Exact ties and coincident points: a lattice whose neighbours are equally
  // far, and a copy of a point.
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) points.push_back({i / 8.0, j / 8.0});
  points.push_back(points[5]);
  for (const double radius : {0.0, 0.01, 0.125, 0.3, 0.8}) {
    const NeighbourLists near(points, radius);
    EXPECT_EQ(near.radius2(), radius * radius);
    for (std::uint32_t i = 0; i < points.size(); ++i) {
      std::vector<std::pair<double, std::uint32_t>> expected, got;
      for (std::uint32_t j = 0; j < points.size(); ++j) {
        const double d2 = brute_distance2(points[i], points[j]);
        if (j != i && d2 <= radius * radius) expected.emplace_back(d2, j);
      }
      std::sort(expected.begin(), expected.end());
      for (const auto& neighbour : near.of(i)) got.emplace_back(neighbour.distance2, neighbour.index);
      ASSERT_EQ(got, expected) << "point " << i << " radius " << radius;
    }
  }
}

TEST(MaxTree, TopIsTheLargestValueTiesToTheLowestIndex) {
  MaxTree tree(37);
  std::vector<double> values(37, MaxTree::kAbsent);
  for (std::uint32_t round = 0; round < 500; ++round) {
    const auto index = static_cast<std::uint32_t>((round * 7919u) % 37u);
    const double value = static_cast<double>((round * 104729u) % 11u);  // many ties
    tree.set(index, value);
    values[index] = value;
    const auto best = std::max_element(values.begin(), values.end());  // the first of equal maxima
    ASSERT_EQ(tree.top(), static_cast<std::uint32_t>(best - values.begin()));
    ASSERT_EQ(tree.top_value(), *best);
  }
}

TEST(OwnerLists, ListWhatEachOwnerOwns) {
  OwnerLists owners(6);
  owners.assign(0, 5);
  owners.assign(1, 5);
  owners.assign(2, 4);
  owners.assign(1, 4);  // moves
  std::set<std::uint32_t> of4, of5;
  owners.for_each_owned(4, [&](std::uint32_t x) { of4.insert(x); });
  owners.for_each_owned(5, [&](std::uint32_t x) { of5.insert(x); });
  EXPECT_EQ(of4, (std::set<std::uint32_t>{1, 2}));
  EXPECT_EQ(of5, (std::set<std::uint32_t>{0}));
  std::vector<std::uint32_t> released;
  owners.release_all(4, released);
  EXPECT_EQ(std::set<std::uint32_t>(released.begin(), released.end()), (std::set<std::uint32_t>{1, 2}));
  EXPECT_EQ(owners.owner(1), kNoPoint);
  EXPECT_EQ(owners.owner(0), 5u);
}
