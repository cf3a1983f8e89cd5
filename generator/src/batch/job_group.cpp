// SPDX-License-Identifier: GPL-3.0-or-later
#include "batch/job_group.h"

#include <cstdint>
#include <utility>

#include "order/lattice_start.h"
#include "partition/options.h"
#include "util/int_list.h"

namespace fpo::gen {

namespace {

constexpr std::uint64_t kMaxN = 1u << 22;

}  // namespace

const std::vector<OptionSpec>& job_group_option_specs() {
  static const std::vector<OptionSpec> specs = {{"n", true},
                                                {"seeds", true},
                                                {"method", true},
                                                {"variant", true},
                                                {"hybrid-switch", true},
                                                {"order", true},
                                                {"candidates", true},
                                                {"dart-radius", true},
                                                {"lloyd-iterations", true},
                                                {"stop-mindist", true},
                                                {"stop-converged", true},
                                                {"max-passes", true},
                                                {"restarts", true},
                                                {"stall-passes", true},
                                                {"restart-shake", true},
                                                {"partitions", true},
                                                {"partition-method", true},
                                                {"triangulation", true},
                                                {"threads", true},
                                                {"progressive", false},
                                                {"prefix-target", true},
                                                {"full-target", true},
                                                {"relax-passes", true},
                                                {"spread-passes", true},
                                                {"progressive-start", true},
                                                {"lattice-jitter", true}};
  return specs;
}

JobGroup parse_job_group(const Options& options) {
  JobGroup group;
  try {
    group.ns = parse_int_list(options.required("n"));
    group.seeds = parse_int_list(options.get("seeds").value_or("0"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("bad list ") + e.what());
  }
  for (const std::uint64_t n : group.ns) {
    if (n < 2) throw UsageError("n must be at least 2 (got " + std::to_string(n) + ")");
    if (n > kMaxN) throw UsageError("n must be at most " + std::to_string(kMaxN) + " (got " + std::to_string(n) + ")");
  }
  for (const std::uint64_t seed : group.seeds)
    if (seed > static_cast<std::uint64_t>(INT64_MAX)) throw UsageError("seed too large: " + std::to_string(seed));

  MethodOptions& method_options = group.method_options;
  StopRule& rule = method_options.rule;
  try {
    const std::string method = options.get("method").value_or("fpo");
    method_options.method = parse_set_method(method);
    // "fpo-local" names a variant: it must be one, and agree with --variant.
    std::string variant = options.get("variant").value_or("");
    if (method_options.method == SetMethod::Fpo && method.rfind("fpo-", 0) == 0) {
      const std::string named = method.substr(4);
      if (named != "global" && named != "local" && named != "hybrid")
        throw UsageError("unknown method '" + method + "' (FPO methods: fpo, fpo-global, fpo-local, fpo-hybrid)");
      if (!variant.empty() && variant != named)
        throw UsageError("--method " + method + " and --variant " + variant + " disagree");
      variant = named;
    }
    method_options.fpo.variant = parse_variant(variant.empty() ? "global" : variant);
    method_options.fpo.order = parse_visit_order(options.get("order").value_or("index"));
    method_options.fpo.triangulation = parse_triangulation(options.get("triangulation").value_or("flat"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const bool is_fpo = method_options.has_fpo_stage();
  for (const char* fpo_only : {"variant", "order", "triangulation", "threads", "hybrid-switch", "stop-mindist",
                               "stop-converged", "max-passes", "restarts", "stall-passes", "restart-shake"})
    if (!is_fpo && options.has(fpo_only))
      throw UsageError(std::string("--") + fpo_only +
                       " applies to --method fpo only (and its stratified forms fpo-nrooks, fpo-clamped)");
  const std::uint64_t threads = options.get_uint("threads", 1);
  if (threads < 1 || threads > 32) throw UsageError("--threads must be between 1 and 32");
  if (threads > 1 && method_options.fpo.order != VisitOrder::Strips)
    throw UsageError("--threads applies to --order strips only");
  method_options.fpo.threads = static_cast<unsigned>(threads);
  if (method_options.fpo.order == VisitOrder::Strips && method_options.fpo.triangulation == TriangulationKind::Cgal)
    throw UsageError("--order strips needs --triangulation flat (its zones are the flat triangulation's)");
  if (const auto hybrid_switch = options.get_double("hybrid-switch")) {
    if (method_options.fpo.variant != Variant::Hybrid)
      throw UsageError("--hybrid-switch applies to --variant hybrid only");
    if (!(*hybrid_switch > 0 && *hybrid_switch < 1.5)) throw UsageError("--hybrid-switch must lie in (0, 1.5)");
    method_options.fpo.hybrid_switch = *hybrid_switch;
  }
  // A baseline's own option with another method would be accepted and never used.
  for (const auto& [option, method] : {std::pair<const char*, const char*>{"candidates", "best-candidate"},
                                       {"dart-radius", "dart"},
                                       {"lloyd-iterations", "lloyd"}})
    if (options.has(option) && method_options.name() != method)
      throw UsageError(std::string("--") + option + " applies to --method " + method + " only");
  const std::uint64_t candidates = options.get_uint("candidates", method_options.candidates);
  if (candidates < 1 || candidates > 1000) throw UsageError("--candidates must be between 1 and 1000");
  method_options.candidates = static_cast<std::uint32_t>(candidates);
  if (const auto radius = options.get_double("dart-radius")) {
    if (!(*radius > 0 && *radius <= 1)) throw UsageError("--dart-radius must lie in (0, 1]");
    method_options.dart_radius = *radius;
  }
  const std::uint64_t iterations = options.get_uint("lloyd-iterations", method_options.lloyd_iterations);
  if (iterations > 1'000'000) throw UsageError("--lloyd-iterations must be at most 1000000");
  method_options.lloyd_iterations = static_cast<std::uint32_t>(iterations);
  for (const std::uint64_t n : group.ns) {
    try {
      method_options.check_n(static_cast<std::uint32_t>(n));
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }

  rule.converged_eps = options.get_double("stop-converged");
  rule.min_delta = options.get_double("stop-mindist");
  if (!rule.min_delta && !rule.converged_eps) rule.min_delta = 0.925;
  if (rule.min_delta && !(*rule.min_delta > 0)) throw UsageError("--stop-mindist must be positive");
  if (rule.converged_eps && !(*rule.converged_eps > 0)) throw UsageError("--stop-converged must be positive");
  const std::uint64_t max_passes = options.get_uint("max-passes", rule.max_passes);
  if (max_passes > 100'000'000) throw UsageError("--max-passes must be at most 100000000");
  rule.max_passes = static_cast<std::uint32_t>(max_passes);

  RestartPolicy& restarts = method_options.restarts;
  const std::uint64_t max_restarts = options.get_uint("restarts", restarts.max_restarts);
  const std::uint64_t stall_passes = options.get_uint("stall-passes", restarts.stall_passes);
  if (max_restarts > 100000) throw UsageError("--restarts must be at most 100000");
  if (stall_passes < 1 || stall_passes > 100000) throw UsageError("--stall-passes must be between 1 and 100000");
  restarts.max_restarts = static_cast<std::uint32_t>(max_restarts);
  restarts.stall_passes = static_cast<std::uint32_t>(stall_passes);
  if (const auto shake = options.get_double("restart-shake")) restarts.shake = *shake;
  try {
    restarts.check();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if ((options.has("stall-passes") || options.has("restart-shake")) && !rule.min_delta)
    throw UsageError("--stall-passes and --restart-shake need a delta_X target (--stop-mindist)");

  group.method = method_options.name();
  group.progressive = options.has("progressive");
  if (!group.progressive)
    for (const char* progressive_only :
         {"prefix-target", "full-target", "relax-passes", "spread-passes", "progressive-start", "lattice-jitter"})
      if (options.has(progressive_only))
        throw UsageError(std::string("--") + progressive_only + " applies to --progressive only");
  if (group.progressive) {
    if (!is_fpo) throw UsageError("--progressive applies to --method fpo only");
    RelaxOptions& relax = group.relax;
    if (const auto t = options.get_double("prefix-target")) relax.prefix_target = *t;
    if (const auto t = options.get_double("full-target")) relax.full_target = *t;
    if (!(relax.prefix_target > 0 && relax.prefix_target <= 1.5))
      throw UsageError("--prefix-target must lie in (0, 1.5]");
    if (!(relax.full_target > 0 && relax.full_target <= 1.5)) throw UsageError("--full-target must lie in (0, 1.5]");
    const std::uint64_t passes = options.get_uint("relax-passes", relax.passes);
    if (passes > 100'000) throw UsageError("--relax-passes must be at most 100000");
    relax.passes = static_cast<std::uint32_t>(passes);
    const std::uint64_t spread = options.get_uint("spread-passes", relax.spread_passes);
    if (spread > 100'000) throw UsageError("--spread-passes must be at most 100000");
    relax.spread_passes = static_cast<std::uint32_t>(spread);
    try {
      relax.start = parse_progressive_start(options.get("progressive-start").value_or("fpo"));
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    if (relax.start == ProgressiveStart::Lattice) {
      // No FPO stage: its options would change nothing.
      for (const char* fpo_only : {"variant", "order", "triangulation", "threads", "hybrid-switch", "stop-mindist",
                                   "stop-converged", "max-passes", "restarts", "stall-passes", "restart-shake"})
        if (options.has(fpo_only))
          throw UsageError(std::string("--") + fpo_only +
                           " does not apply to --progressive-start lattice (no FPO stage)");
      for (const std::uint64_t n : group.ns)
        if (n > UINT32_MAX || !has_lattice_start(static_cast<std::uint32_t>(n)))
          throw UsageError("--progressive-start lattice needs n a power of two >= 4 (got " + std::to_string(n) + ")");
      if (const auto jitter = options.get_double("lattice-jitter")) relax.jitter = *jitter;
      if (!(relax.jitter >= 0 && relax.jitter <= 1)) throw UsageError("--lattice-jitter must lie in [0, 1]");
    } else if (options.has("lattice-jitter")) {
      throw UsageError("--lattice-jitter applies to --progressive-start lattice only");
    }
    group.method = "fpo-progressive";
  }
  group.partition_counts = options.has("partitions")
                               ? parse_subset_counts("partitions", *options.get("partitions"), group.ns)
                               : std::vector<std::uint32_t>{};
  if (options.has("partition-method") && !options.has("partitions"))
    throw UsageError("--partition-method applies to --partitions only");
  group.partition_method = parse_partition_method_option(options.get("partition-method"));
  return group;
}

}  // namespace fpo::gen
