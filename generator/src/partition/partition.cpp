// SPDX-License-Identifier: GPL-3.0-or-later
#include "partition/partition.h"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <stdexcept>

#include "optimizer/optimize.h"
#include "torus/spatial_order.h"

namespace fpo::gen {

const char* partition_method_name(PartitionMethod method) {
  switch (method) {
    case PartitionMethod::Greedy:
      return "greedy";
    case PartitionMethod::Refined:
      return "refined";
  }
  return "unknown";
}

PartitionMethod parse_partition_method(const std::string& name) {
  if (name == "greedy") return PartitionMethod::Greedy;
  if (name == "refined") return PartitionMethod::Refined;
  throw std::invalid_argument("unknown partition method '" + name + "' (known: greedy, refined)");
}

std::string partition_problem(std::uint64_t n, std::uint64_t k) {
  const std::string both = " (n = " + std::to_string(n) + ", k = " + std::to_string(k) + ")";
  if (k < 1) return "k must be at least 1" + both;
  if (k > n) return "k must not exceed n" + both;
  if (n % k != 0) return "k must divide n" + both;
  if (k > 1 && n / k < 2) return "every subset needs at least 2 points, so k must be at most n / 2" + both;
  return {};
}

Permutation partition_points(const PointList& points, std::uint32_t k, PartitionMethod method) {
  const std::string problem = partition_problem(points.size(), k);
  if (!problem.empty()) throw std::invalid_argument(problem);
  if (k == 1) {
    Permutation identity(points.size());
    std::iota(identity.begin(), identity.end(), 0u);
    return identity;
  }
  // The algorithms run on the points in Hilbert order, for cache locality;
  // their result is mapped back to the caller's indices.
  const std::vector<std::uint32_t> order = hilbert_order(points);
  PointList ordered(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) ordered[i] = points[order[i]];
  Permutation permutation =
      method == PartitionMethod::Greedy ? partition_greedy(ordered, k) : partition_refined(ordered, k);
  for (std::uint32_t& index : permutation) index = order[index];
  // Canonical: each subset's indices ascending.
  const std::size_t m = points.size() / k;
  for (std::size_t j = 0; j < k; ++j)
    std::sort(permutation.begin() + static_cast<std::ptrdiff_t>(j * m),
              permutation.begin() + static_cast<std::ptrdiff_t>((j + 1) * m));
  return permutation;
}

PointList subset_points(const PointList& points, const Permutation& permutation, std::uint32_t k, std::uint32_t j) {
  const std::size_t m = permutation.size() / k;
  PointList subset(m);
  for (std::size_t i = 0; i < m; ++i) subset[i] = points[permutation[j * m + i]];
  return subset;
}

PartitionQuality measure_partition(const PointList& points, const Permutation& permutation, std::uint32_t k) {
  PartitionQuality quality;
  for (std::uint32_t j = 0; j < k; ++j)
    quality.subsets.push_back(measure_quality(subset_points(points, permutation, k, j)));
  auto min_of = [&](double fpo_quality::*field) {
    double low = quality.subsets.front().*field;
    for (const fpo_quality& q : quality.subsets) low = std::min(low, q.*field);
    return low;
  };
  auto mean_of = [&](double fpo_quality::*field) {
    double sum = 0;
    for (const fpo_quality& q : quality.subsets) sum += q.*field;
    return sum / static_cast<double>(k);
  };
  quality.delta_min_min = min_of(&fpo_quality::delta_min);
  quality.delta_min_mean = mean_of(&fpo_quality::delta_min);
  quality.delta_avg_min = min_of(&fpo_quality::delta_avg);
  quality.delta_avg_mean = mean_of(&fpo_quality::delta_avg);
  return quality;
}

PartitionResult make_partition(const PointList& points, std::uint32_t k, PartitionMethod method) {
  PartitionResult result;
  const auto t0 = std::chrono::steady_clock::now();
  result.permutation = partition_points(points, k, method);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.quality = measure_partition(points, result.permutation, k);
  return result;
}

std::string partition_params_json(PartitionMethod) { return "{}"; }

}  // namespace fpo::gen
