// SPDX-License-Identifier: GPL-3.0-or-later
// Every way `fpo generate` can make a set: FPO (three variants) and the
// baselines it is compared against (analysis/baselines/baselines.h).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "methods/stratified_fpo.h"
#include "optimizer/optimize.h"
#include "optimizer/restarts.h"

namespace fpo::gen {

enum class SetMethod {
  Fpo,
  Random,
  Jittered,
  BestCandidate,
  Dart,
  Lloyd,
  // Stratified (docs/stratified.md): FPO under n-rooks or net
  // constraints, the rank-clamped FPO baseline, and the stratified baselines.
  FpoNrooks,
  FpoNet,
  FpoClamped,
  Lattice,
  SobolOwen,
  Pmj02
};

struct MethodOptions {
  SetMethod method = SetMethod::Fpo;
  OptimizeOptions fpo;                    // variant, visit order, hybrid switch
  StopRule rule;                          // FPO stopping rules
  RestartPolicy restarts;                 // FPO restarts below the delta_X target
  std::uint32_t candidates = 10;          // best-candidate: k (k * i candidates for point i)
  double dart_radius = 0.75;              // dart: radius relative to d_max
  std::uint32_t lloyd_iterations = 1000;  // lloyd
  StratifiedOptions stratified;           // fpo-nrooks, fpo-net

  // Methods with an FPO stage take the FPO options (variant, order, stop rule).
  bool has_fpo_stage() const {
    return method == SetMethod::Fpo || method == SetMethod::FpoNrooks || method == SetMethod::FpoClamped;
  }

  // The stored method: "fpo-global", "random", "jittered", "best-candidate", "dart", "lloyd",
  // "fpo-nrooks", "fpo-net", "fpo-clamped", "lattice", "sobol-owen", "pmj02".
  std::string name() const;
  // Canonical JSON of the parameters that change this method's output for
  // n points (FPO: the restart policy only where it applies, so sets of
  // larger n keep the params they had before restarts existed).
  std::string params_json(std::uint32_t n) const;
  // Throws std::invalid_argument if the method cannot make n points (jittered
  // needs a square n, fpo-net a power of two) or its FPO stage cannot honour
  // the FPO options at n (check_engine_options, optimizer/optimize.h).
  void check_n(std::uint32_t n) const;
};

// "fpo" (or "fpo-global" etc.), "random", ... ; throws std::invalid_argument naming the known ones.
SetMethod parse_set_method(const std::string& name);

struct GeneratedSet {
  PointList points;
  std::uint32_t passes = 0;        // FPO passes or Lloyd iterations; 0 for the others
  std::string stop_reason;         // FPO's stop reason; "complete" for the others
  std::uint32_t restarts = 0;      // FPO restarts after the first attempt
  std::uint32_t best_attempt = 0;  // the attempt kept
  fpo_quality quality{};           // the exact measure
  double seconds = 0;
};

// Makes the set of n points for `seed`. FPO reports each pass to `on_pass`.
GeneratedSet generate_set(const MethodOptions& options, std::uint32_t n, std::uint64_t seed,
                          const std::function<void(const PassProgress&)>& on_pass = {});

}  // namespace fpo::gen
