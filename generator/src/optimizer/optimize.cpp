// SPDX-License-Identifier: GPL-3.0-or-later
#include "optimizer/optimize.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "optimizer/farthest_point_optimizer.h"
#include "optimizer/fpo_engine.h"
#include "optimizer/restarts.h"
#include "optimizer/small_n_engine.h"
#include "torus/spatial_order.h"
#include "util/json_writer.h"

namespace fpo::gen {

std::string OptimizeOptions::method() const {
  switch (variant) {
    case Variant::Global:
      return "fpo-global";
    case Variant::Local:
      return "fpo-local";
    case Variant::Hybrid:
      return "fpo-hybrid";
  }
  return "fpo-unknown";
}

std::string OptimizeOptions::params_json(const StopRule& rule) const {
  RestartPolicy off;
  off.max_restarts = 0;
  return params_json(rule, off);
}

std::string OptimizeOptions::params_json(const StopRule& rule, const RestartPolicy& restarts) const {
  // Keys in sorted order (JsonObject writes them as added).
  const bool with_restarts = rule.min_delta && restarts.max_restarts > 0;
  JsonObject json;
  if (variant == Variant::Hybrid) json.add("hybrid_switch", hybrid_switch);
  json.add("max_passes", static_cast<std::uint64_t>(rule.max_passes));
  json.add("order", std::string_view(visit_order_name(order)));
  if (with_restarts) {
    json.add("restart_shake", restarts.shake);
    json.add("restarts", static_cast<std::uint64_t>(restarts.max_restarts));
    json.add("stall_passes", static_cast<std::uint64_t>(restarts.stall_passes));
  }
  json.add_optional("stop_converged", rule.converged_eps);
  json.add_optional("stop_mindist", rule.min_delta);
  return json.str();
}

Variant parse_variant(const std::string& name) {
  if (name == "global") return Variant::Global;
  if (name == "local") return Variant::Local;
  if (name == "hybrid") return Variant::Hybrid;
  throw std::invalid_argument("unknown variant '" + name + "' (known: global, local, hybrid)");
}

VisitOrder parse_visit_order(const std::string& name) {
  if (name == "index") return VisitOrder::Index;
  if (name == "hilbert") return VisitOrder::Hilbert;
  if (name == "strips") return VisitOrder::Strips;
  throw std::invalid_argument("unknown visit order '" + name + "' (known: index, hilbert, strips)");
}

const char* visit_order_name(VisitOrder order) {
  switch (order) {
    case VisitOrder::Index:
      return "index";
    case VisitOrder::Hilbert:
      return "hilbert";
    case VisitOrder::Strips:
      return "strips";
  }
  return "unknown";
}

const char* stop_reason_name(StopReason reason) {
  switch (reason) {
    case StopReason::MindistReached:
      return "mindist";
    case StopReason::Converged:
      return "converged";
    case StopReason::FixedPoint:
      return "fixed-point";
    case StopReason::MaxPasses:
      return "max-passes";
    case StopReason::Stalled:
      return "stalled";
  }
  return "unknown";
}

fpo_quality measure_quality(const PointList& points) {
  fpo_quality quality{};
  const int rc = fpo_measure(interleaved(points), points.size(), &quality, nullptr);
  if (rc != FPO_OK) throw std::runtime_error(std::string("measure failed: ") + fpo_errstr(rc));
  return quality;
}

namespace {

// The periodic engine's scope for the variant; the tiled engine always
// searches globally.
void set_scope_for(FpoEngine& optimizer, SearchScope scope) { optimizer.set_scope(scope); }
void set_scope_for(SmallNEngine&, SearchScope) {}

std::size_t run_one_pass(FpoEngine& optimizer, const OptimizeOptions& options) {
  switch (options.order) {
    case VisitOrder::Index:
      return optimizer.run_pass();
    case VisitOrder::Hilbert:
      return optimizer.run_pass(hilbert_order(optimizer.points()));
    case VisitOrder::Strips:
      return optimizer.run_strip_pass(options.threads);
  }
  return optimizer.run_pass();
}
// The small-n engine runs global passes only (check_engine_options).
std::size_t run_one_pass(SmallNEngine& optimizer, const OptimizeOptions& options) {
  return options.order == VisitOrder::Hilbert ? optimizer.run_pass(hilbert_order(optimizer.points()))
                                              : optimizer.run_pass();
}

// A run creeping towards a limit below the target: over the last three
// windows of K passes the gains of delta_X shrink geometrically (g1 < g2 / 2),
// and the geometric series they predict ends below `target`. Only after
// kStallProjectionWindows windows, when the fast early phase is over.
bool projected_short(const std::vector<double>& history, std::uint32_t window, double target) {
  const std::size_t k = window;
  if (history.size() <= StopRule::kStallProjectionWindows * k) return false;
  const std::size_t p = history.size() - 1;
  const double g1 = history[p] - history[p - k], g2 = history[p - k] - history[p - 2 * k];
  if (!(g2 > 0) || g1 < 0 || !(g1 < g2 / 2)) return false;
  const double q = g1 / g2;
  return history[p] + g1 * q / (1 - q) < target;
}

// The stall rule (StopRule::stall_passes): delta_X and the pass at which it
// last rose by kStallGain, and delta_X after every pass, for its projection.
class StallWatch {
 public:
  StallWatch(const StopRule& rule, double start_delta_min)
      : rule_(rule), mark_(start_delta_min), history_{start_delta_min} {}
  // After each pass: true once the run stalled.
  bool stalled(const PassProgress& progress) {
    if (!rule_.stall_passes) return false;
    history_.push_back(progress.quality.delta_min);
    if (progress.quality.delta_min >= mark_ + StopRule::kStallGain) {
      mark_ = progress.quality.delta_min;
      mark_pass_ = progress.pass;
    } else if (progress.pass - mark_pass_ >= *rule_.stall_passes) {
      return true;
    }
    return rule_.min_delta && projected_short(history_, *rule_.stall_passes, *rule_.min_delta);
  }

 private:
  const StopRule& rule_;
  double mark_;
  std::uint32_t mark_pass_ = 0;
  std::vector<double> history_;
};

template <class Engine>
OptimizeResult run_passes(Engine& optimizer, const StopRule& rule, const OptimizeOptions& options,
                          const std::function<void(const PassProgress&)>& on_pass,
                          std::chrono::steady_clock::time_point t0) {
  OptimizeResult result;
  PassProgress progress;
  progress.quality = measure_quality(optimizer.points());
  int calm_passes = 0;

  // Between passes the rules read the triangulation's mindists (cheap); a
  // mindist stop is confirmed by the exact measure, which the result reports.
  const double d_max = fpo_d_max(optimizer.size());
  auto read_quality = [&] {
    const EdgeMindists edges = optimizer.edge_mindists();
    progress.quality = {edges.d_min, edges.d_avg, d_max, edges.d_min / d_max, edges.d_avg / d_max};
  };
  auto reached_mindist = [&] {
    if (!rule.min_delta || progress.quality.delta_min < *rule.min_delta) return false;
    progress.quality = measure_quality(optimizer.points());
    return progress.quality.delta_min >= *rule.min_delta;
  };
  StallWatch stall(rule, progress.quality.delta_min);
  if (reached_mindist()) {
    result.reason = StopReason::MindistReached;
  } else {
    while (true) {
      if (progress.pass >= rule.max_passes) {
        result.reason = StopReason::MaxPasses;
        break;
      }
      const double previous_avg = progress.quality.delta_avg;
      if (options.variant == Variant::Hybrid && previous_avg >= options.hybrid_switch)
        set_scope_for(optimizer, SearchScope::Local);
      progress.moved = run_one_pass(optimizer, options);
      ++progress.pass;
      read_quality();
      if (on_pass) on_pass(progress);

      if (reached_mindist()) {
        result.reason = StopReason::MindistReached;
        break;
      }
      if (progress.moved == 0) {
        result.reason = StopReason::FixedPoint;
        break;
      }
      if (stall.stalled(progress)) {
        result.reason = StopReason::Stalled;
        break;
      }
      if (rule.converged_eps) {
        const double change = std::fabs(progress.quality.delta_avg - previous_avg) / previous_avg;
        calm_passes = change < *rule.converged_eps ? calm_passes + 1 : 0;
        if (calm_passes >= StopRule::kConvergedPasses) {
          result.reason = StopReason::Converged;
          break;
        }
      }
    }
  }
  // A mindist stop has just measured the final points exactly.
  if (result.reason != StopReason::MindistReached) progress.quality = measure_quality(optimizer.points());
  result.points = optimizer.points();
  result.passes = progress.pass;
  result.quality = progress.quality;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace

Engine choose_engine(std::size_t n, const OptimizeOptions& options) {
  // The rule (optimize.h): below 128 points only the small-n engine is
  // fast; up to 256 it is the cheaper of two engines that make the same
  // global moves (CGAL's triangulation, when asked for, runs on FpoEngine).
  if (n < kSmallNEngineBelowN) return Engine::SmallN;
  if (options.variant == Variant::Global && options.triangulation == TriangulationKind::Flat &&
      n <= kSmallNEngineGlobalMaxN)
    return Engine::SmallN;
  return Engine::Fpo;
}

void check_engine_options(std::size_t n, const OptimizeOptions& options) {
  if (options.order == VisitOrder::Strips && options.variant == Variant::Global)
    throw std::invalid_argument(
        "--order strips orders local passes: use it with --variant local or hybrid (global passes run in index "
        "order)");
  if (choose_engine(n, options) != Engine::SmallN) return;
  const std::string below = "below n = " + std::to_string(kSmallNEngineBelowN) + " (n = " + std::to_string(n) + ")";
  if (options.variant != Variant::Global)
    throw std::invalid_argument(options.method() + " " + below +
                                ": the small-n engine searches globally only; use --variant global "
                                "(docs/internals/small-n.md)");
  if (options.triangulation == TriangulationKind::Cgal)
    throw std::invalid_argument("--triangulation cgal " + below +
                                ": the small-n engine runs on the flat triangulation and the tiled engine "
                                "(docs/internals/small-n.md)");
}

OptimizeResult optimize(const PointList& start, const StopRule& rule, const OptimizeOptions& options,
                        const std::function<void(const PassProgress&)>& on_pass) {
  const auto t0 = std::chrono::steady_clock::now();
  check_engine_options(start.size(), options);
  if (choose_engine(start.size(), options) == Engine::SmallN) {
    SmallNEngine optimizer(start);
    return run_passes(optimizer, rule, options, on_pass, t0);
  }
  FpoEngine optimizer(start, options.variant == Variant::Local ? SearchScope::Local : SearchScope::Global,
                      options.triangulation);
  return run_passes(optimizer, rule, options, on_pass, t0);
}

}  // namespace fpo::gen
