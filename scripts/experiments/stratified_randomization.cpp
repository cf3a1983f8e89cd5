// SPDX-License-Identifier: MIT
// Experiment (docs/stratified.md, "In the render benchmark"): how a
// stored fpo-nrooks set should be randomized per pixel. Half-plane
// [s_axis < t] and square-light integrands (as in fpo render-bench), 40000
// trials over the 8 sets of seeds 0-7, against Owen-scrambled Sobol:
//   toroidal shift        x' = wrap(x + u)                (what set:METHOD does)
//   stratum shift+rejitter x' = ((col(x) + floor(u n)) mod n + w) / n, w uniform
// Build and run from the repository root after scripts/build:
//   g++ -O2 -std=c++17 -Igenerator/src -Ilib/include scripts/experiments/stratified_randomization.cpp \
//     build/generator/libfpo_generator_core.a build/generator/libfpo_analysis.a build/generator/libfpo_baselines.a \
//     build/generator/libfpo_measures.a build/generator/libfpo_torus.a \
//     build/lib/libfpo_runtime.a -lgmp -lmpfr -lsqlite3 -lpthread -o /tmp/stratified_randomization
//   /tmp/stratified_randomization
#include <cmath>
#include <cstdio>

#include "measures/stratification.h"
#include "methods/baselines/stratified_sets.h"
#include "methods/set_method.h"
#include "torus/random_points.h"
using namespace fpo::gen;
int main() {
  for (std::uint32_t n : {16u, 64u}) {
    std::vector<PointList> sets;
    MethodOptions o;
    o.method = SetMethod::FpoNrooks;
    for (int s = 0; s < 8; ++s) sets.push_back(generate_set(o, n, s).points);
    double mse_shift = 0, mse_strata = 0, mse_owen = 0, mse_sq_shift = 0, mse_sq_strata = 0, mse_sq_owen = 0;
    const int trials = 40000;
    for (int k = 0; k < trials; ++k) {
      const PointList& p = sets[k % 8];
      double t = hashed_unit(99, k, 0);
      int axis = hashed_unit(99, k, 1) < 0.5;
      double u = hashed_unit(7, k, 0), v = hashed_unit(7, k, 1);
      // square light [a,a+w)x[b,b+w) clipped
      double w = 0.2 + 0.6 * hashed_unit(99, k, 2), a = -w + (1 + w) * hashed_unit(99, k, 3),
             b = -w + (1 + w) * hashed_unit(99, k, 4);
      auto ref_sq = (std::min(a + w, 1.0) - std::max(a, 0.0)) * (std::min(b + w, 1.0) - std::max(b, 0.0));
      auto inside = [&](double x, double y) { return x >= a && x < a + w && y >= b && y < b + w; };
      int c1 = 0, c2 = 0, c3 = 0;
      int q1 = 0, q2 = 0, q3 = 0;
      const auto ox = static_cast<std::uint64_t>(u * n), oy = static_cast<std::uint64_t>(v * n);
      PointList owen = analysis::owen_sobol_points(n, 1000 + k);
      for (std::uint32_t i = 0; i < n; ++i) {
        double x1 = wrap01(p[i].x + u), y1 = wrap01(p[i].y + v);
        double x2 = ((analysis::exact_stratum(p[i].x, n) + ox) % n + hashed_unit(11, k * 4096ull + i, 0)) / n;
        double y2 = ((analysis::exact_stratum(p[i].y, n) + oy) % n + hashed_unit(11, k * 4096ull + i, 1)) / n;
        c1 += (axis ? x1 : y1) < t;
        c2 += (axis ? x2 : y2) < t;
        c3 += (axis ? owen[i].x : owen[i].y) < t;
        q1 += inside(x1, y1);
        q2 += inside(x2, y2);
        q3 += inside(owen[i].x, owen[i].y);
      }
      auto sq = [](double e) { return e * e; };
      mse_shift += sq(c1 / double(n) - t);
      mse_strata += sq(c2 / double(n) - t);
      mse_owen += sq(c3 / double(n) - t);
      mse_sq_shift += sq(q1 / double(n) - ref_sq);
      mse_sq_strata += sq(q2 / double(n) - ref_sq);
      mse_sq_owen += sq(q3 / double(n) - ref_sq);
    }
    std::printf(
        "n %u half-plane MSE: toroidal shift %.3e, stratum shift + rejitter %.3e, owen-sobol %.3e | square-light: %.3e "
        "%.3e %.3e\n",
        n, mse_shift / trials, mse_strata / trials, mse_owen / trials, mse_sq_shift / trials, mse_sq_strata / trials,
        mse_sq_owen / trials);
  }
}
