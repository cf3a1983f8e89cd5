// SPDX-License-Identifier: GPL-3.0-or-later
#include "methods/set_method.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "analysis/baselines/baselines.h"
#include "analysis/baselines/lloyd.h"
#include "analysis/baselines/pmj02.h"
#include "analysis/baselines/stratified_sets.h"
#include "torus/random_points.h"
#include "util/json_writer.h"

namespace fpo::gen {

std::string MethodOptions::name() const {
  switch (method) {
    case SetMethod::Fpo:
      return fpo.method();
    case SetMethod::Random:
      return "random";
    case SetMethod::Jittered:
      return "jittered";
    case SetMethod::BestCandidate:
      return "best-candidate";
    case SetMethod::Dart:
      return "dart";
    case SetMethod::Lloyd:
      return "lloyd";
    case SetMethod::FpoNrooks:
      return "fpo-nrooks";
    case SetMethod::FpoNet:
      return "fpo-net";
    case SetMethod::FpoClamped:
      return "fpo-clamped";
    case SetMethod::Lattice:
      return "lattice";
    case SetMethod::SobolOwen:
      return "sobol-owen";
    case SetMethod::Pmj02:
      return "pmj02";
  }
  return "unknown";
}

namespace {

// The FPO stage of fpo-nrooks and fpo-clamped is the fpo-global set of the
// seed: the same run, restarts included.
RestartedResult fpo_stage(const MethodOptions& options, std::uint32_t n, std::uint64_t seed) {
  return optimize_with_restarts(uniform_random_points(n, seed), seed, options.rule, options.fpo, options.restarts);
}

std::string fpo_stage_params(const MethodOptions& options, std::uint32_t n) {
  if (restarts_apply(n, options.rule, options.restarts)) return options.fpo.params_json(options.rule, options.restarts);
  return options.fpo.params_json(options.rule);
}

}  // namespace

std::string MethodOptions::params_json(std::uint32_t n) const {
  JsonObject json;
  switch (method) {
    case SetMethod::Fpo: {
      if (restarts_apply(n, rule, restarts)) return fpo.params_json(rule, restarts);
      return fpo.params_json(rule);
    }
    case SetMethod::BestCandidate:
      json.add("candidates", std::uint64_t{candidates});
      break;
    case SetMethod::Dart:
      json.add("radius", dart_radius);
      break;
    case SetMethod::Lloyd:
      json.add("iterations", std::uint64_t{lloyd_iterations});
      break;
    case SetMethod::FpoNrooks:
      json.add("converged", stratified.converged_eps);
      json.add("fpo", fpo_stage_params(*this, n));
      json.add("fpo_variant", std::string_view(fpo.method()));
      json.add("max_passes", std::uint64_t{stratified.max_passes});
      json.add("window", stratified.window);
      break;
    case SetMethod::FpoNet:
      json.add("converged", stratified.converged_eps);
      json.add("max_passes", std::uint64_t{stratified.max_passes});
      json.add("start", std::string_view("sobol-owen"));
      break;
    case SetMethod::FpoClamped:
      json.add("fpo", fpo_stage_params(*this, n));
      json.add("fpo_variant", std::string_view(fpo.method()));
      break;
    case SetMethod::Random:
    case SetMethod::Jittered:
    case SetMethod::Lattice:
    case SetMethod::SobolOwen:
    case SetMethod::Pmj02:
      break;
  }
  return json.str();
}

void MethodOptions::check_n(std::uint32_t n) const {
  if (has_fpo_stage()) check_engine_options(n, fpo);
  if (method == SetMethod::FpoNet && (n & (n - 1)) != 0)
    throw std::invalid_argument("fpo-net needs n a power of two (a (0,m,2)-net), not " + std::to_string(n));
  if (method != SetMethod::Jittered) return;
  auto side = static_cast<std::uint64_t>(std::sqrt(static_cast<double>(n)));
  while (side * side > n) --side;
  while ((side + 1) * (side + 1) <= n) ++side;
  if (side * side != n)
    throw std::invalid_argument("jittered needs a square n, not " + std::to_string(n) + " (nearest: " +
                                std::to_string(side * side) + ", " + std::to_string((side + 1) * (side + 1)) + ")");
}

SetMethod parse_set_method(const std::string& name) {
  if (name == "fpo-nrooks") return SetMethod::FpoNrooks;
  if (name == "fpo-net") return SetMethod::FpoNet;
  if (name == "fpo-clamped") return SetMethod::FpoClamped;
  if (name == "lattice") return SetMethod::Lattice;
  if (name == "sobol-owen") return SetMethod::SobolOwen;
  if (name == "pmj02") return SetMethod::Pmj02;
  if (name == "fpo" || name.rfind("fpo-", 0) == 0) return SetMethod::Fpo;
  if (name == "random") return SetMethod::Random;
  if (name == "jittered") return SetMethod::Jittered;
  if (name == "best-candidate") return SetMethod::BestCandidate;
  if (name == "dart") return SetMethod::Dart;
  if (name == "lloyd") return SetMethod::Lloyd;
  throw std::invalid_argument("unknown method '" + name +
                              "' (known: fpo, random, jittered, best-candidate, dart, lloyd, "
                              "fpo-nrooks, fpo-net, fpo-clamped, lattice, sobol-owen, pmj02)");
}

namespace {
// fpo-nrooks and fpo-clamped: the FPO stage, then the constraint.
void constrained_fpo(const MethodOptions& options, std::uint32_t n, std::uint64_t seed, GeneratedSet& set);
// The methods without an FPO stage.
void other_method(const MethodOptions& options, std::uint32_t n, std::uint64_t seed, GeneratedSet& set);
}  // namespace

GeneratedSet generate_set(const MethodOptions& options, std::uint32_t n, std::uint64_t seed,
                          const std::function<void(const PassProgress&)>& on_pass) {
  GeneratedSet set;
  if (options.method == SetMethod::Fpo) {
    RestartedResult result = optimize_with_restarts(uniform_random_points(n, seed), seed, options.rule, options.fpo,
                                                    options.restarts, on_pass);
    set.points = std::move(result.best.points);
    set.passes = result.passes;
    set.stop_reason = result.stop_reason;
    set.restarts = result.restarts;
    set.best_attempt = result.best_attempt;
    set.quality = result.best.quality;
    set.seconds = result.seconds;
    return set;
  }
  const auto t0 = std::chrono::steady_clock::now();
  if (options.method == SetMethod::FpoNrooks || options.method == SetMethod::FpoClamped)
    constrained_fpo(options, n, seed, set);
  else
    other_method(options, n, seed, set);
  set.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  set.quality = measure_quality(set.points);
  return set;
}

namespace {

void constrained_fpo(const MethodOptions& options, std::uint32_t n, std::uint64_t seed, GeneratedSet& set) {
  // The FPO stage of the same seed, then the constraint.
  const RestartedResult stage = fpo_stage(options, n, seed);
  set.restarts = stage.restarts;
  set.best_attempt = stage.best_attempt;
  if (options.method == SetMethod::FpoNrooks) {
    StratifiedReport report;
    set.points = optimize_nrooks(stage.best.points, options.stratified, report);
    set.passes = stage.passes + report.passes;
    set.stop_reason = report.stop_reason;
  } else {
    set.points = rank_clamped(stage.best.points);
    set.passes = stage.passes;
    set.stop_reason = stage.stop_reason;
  }
}

void other_method(const MethodOptions& options, std::uint32_t n, std::uint64_t seed, GeneratedSet& set) {
  set.stop_reason = "complete";
  switch (options.method) {
    case SetMethod::Random:
      set.points = uniform_random_points(n, seed);
      break;
    case SetMethod::Jittered:
      set.points = analysis::jittered_points(n, seed);
      break;
    case SetMethod::BestCandidate:
      set.points = analysis::best_candidate_points(n, seed, options.candidates);
      break;
    case SetMethod::Dart: {
      analysis::DartThrowingOptions dart;
      dart.relative_radius = options.dart_radius;
      set.points = analysis::dart_throwing_points(n, seed, dart);
      break;
    }
    case SetMethod::Lloyd:
      set.points = analysis::lloyd_points(n, seed, options.lloyd_iterations);
      set.passes = options.lloyd_iterations;
      break;
    case SetMethod::FpoNet: {
      StratifiedReport report;
      set.points = optimize_net(analysis::owen_sobol_points(n, seed), options.stratified, report);
      set.passes = report.passes;
      set.stop_reason = report.stop_reason;
      break;
    }
    case SetMethod::Lattice:
      set.points = analysis::rank1_lattice_points(n, seed);
      break;
    case SetMethod::SobolOwen:
      set.points = analysis::owen_sobol_points(n, seed);
      break;
    case SetMethod::Pmj02:
      set.points = analysis::pmj02_points(n, seed);
      break;
    case SetMethod::Fpo:
    case SetMethod::FpoNrooks:
    case SetMethod::FpoClamped:
      break;
  }
}

}  // namespace

}  // namespace fpo::gen
