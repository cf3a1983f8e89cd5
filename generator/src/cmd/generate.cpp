// SPDX-License-Identifier: GPL-3.0-or-later
// fpo generate: optimize (n, seed) sets in parallel and store each one.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>

#include "batch/job_group.h"
#include "batch/jobs.h"
#include "batch/jobs_file.h"
#include "batch/progress.h"
#include "batch/worker_pool.h"
#include "cmd/cli.h"
#include "methods/set_method.h"
#include "optimizer/optimize.h"
#include "order/order_records.h"
#include "partition/records.h"
#include "store/store.h"
#include "store/version.h"

namespace fpo::gen {

namespace {

constexpr const char* kHelp = R"(usage: fpo generate --store PATH --n LIST [--seeds LIST] [options]
       fpo generate --store PATH --jobs-file FILE [--shard I/N] [--jobs N]

Makes one point set per (n, seed), by farthest-point optimization or a
baseline method, and writes each, with its exact quality statistics, to the
store in its own transaction. A set already stored with the same method, n, seed and
parameters is skipped, so an interrupted or repeated run only does what is
missing. Before it starts, it says how many sets it will make; one run names
at most 1000000 sets (more is refused: split the batch).

options:
  --store PATH          the store (created if missing, upgraded if older)
  --n LIST              point counts; LIST is 256 | 16,64,256 | 100-120 |
                        16..4096:pow2 | 100..1000:100, or a comma-separated mix
  --seeds LIST          seeds (default 0)
  --method M            fpo (default), or a baseline: random, jittered (n a
                        square), best-candidate, dart, lloyd; stratified
                        (docs/stratified.md): fpo-nrooks (FPO, then n-rooks
                        optimization), fpo-net (n a power of two), fpo-clamped
                        (FPO rank-clamped to n-rooks), lattice (best rank-1),
                        sobol-owen, pmj02
  --variant NAME        FPO variant, stored as method fpo-NAME: global
                        (default; the whole triangulation's largest circle),
                        local (the point's own hole), hybrid (global until the
                        average mindist reaches --hybrid-switch, then local);
                        local and hybrid need n >= 128 (below, the small-n
                        engine searches globally and refuses them)
  --hybrid-switch X     delta_avg at which hybrid turns local (default 0.93)
  --order O             FPO visit order: index (default), hilbert, or strips
                        (local passes strip by strip, on --threads threads;
                        local or hybrid variant only)
  --threads T           --order strips: threads of one set's local passes
                        (default 1); any T gives the same sets
  --triangulation T     FPO triangulation: flat (default; flat arrays, CGAL
                        where the 1-sheeted covering fails) or cgal (n >=
                        128); same sets
  --candidates K        best-candidate: k*i candidates for point i (default 10)
  --dart-radius R       dart: minimum distance R * d_max (default 0.75)
  --lloyd-iterations N  lloyd: iterations (default 1000)
  --stop-mindist X      stop once delta_X >= X (default 0.925, off when only
                        --stop-converged is given)
  --stop-converged EPS  stop once the relative change of the average mindist
                        stays below EPS for 3 passes in a row
  --max-passes N        stop after N passes at the latest (default 5000;
                        with restarts, over all attempts)
  --restarts N          n <= 256 with a delta_X target: a run that ends below
                        it (fixed point, or delta_X up by less than 1e-4 in
                        --stall-passes passes) restarts from its best set so
                        far, shaken, at most N times; the best attempt is
                        kept (default 64; 0: off, one attempt as before;
                        docs/internals/small-n.md)
  --stall-passes K      see --restarts (default 12)
  --restart-shake S     a restart moves each point by up to S * d_max
                        (default 0.5; 0 < S <= 2)
  --jobs-file FILE      the groups of sets to make, as JSON (docs/generator.md,
                        "Batch generation"): {"groups": [{"n": "16..1024:pow2",
                        "seeds": "0-3", "variant": "local"}, ...]}; a
                        group's keys, checked as on the command line (and
                        not allowed beside --jobs-file), are:
@JOBS_FILE_KEYS@
  --shard I/N           make only shard I of N (0 <= I < N): the sets at
                        positions I, I+N, ... of the batch (largest n first)
  --jobs N              sets optimized in parallel (default 1)
  --subsets LIST        also split each generated set into K equal subsets for
                        every K of LIST (each must divide every n; 1 is the set
                        itself and stores nothing), stored with the set in the
                        same transaction; sets already stored are not touched
                        (use fpo partition)
  --partition-method M  refined (default) or greedy; needs --subsets
  --progressive         make each FPO set progressive (docs/progressive.md):
                        farthest-point order, then a relaxation that moves the
                        points until every power-of-two prefix and the whole
                        set are well spaced; stored as method fpo-progressive
                        with its nested order (fpo export --progressive)
  --prefix-target X     progressive: delta_X aimed at for the prefixes (0.8)
  --full-target X       progressive: delta_X aimed at for the whole set (0.9);
                        only the ratio of the two targets matters
  --relax-passes N      progressive: relaxation passes at most (default 60)
  --spread-passes N     progressive: then passes raising the prefixes' average
                        mindist at the worst distance reached (default 0)
  --progressive-start S progressive: fpo (default: the FPO set in
                        farthest-point order) or lattice (a jittered nested
                        square lattice, n a power of two, no FPO stage: every
                        power-of-two prefix reaches the targets, but the set
                        stays near a lattice; docs/progressive.md)
  --lattice-jitter J    lattice start: jitter in lattice cells (default 0.2)
  --quiet               no progress bar and no line per finished set
  --help                this text

Each set also stops when a pass moves no point (stop reason fixed-point).
(--partitions, also as a jobs-file key, is the deprecated old name of
--subsets.)
)";

// The most sets one fpo generate run makes (docs/reference/cli.md).
constexpr std::uint64_t kMaxBatchSets = 1'000'000;

struct Outcome {
  Job job;
  std::optional<GeneratedSet> result;
  std::vector<PartitionRecord> partitions;
  std::vector<OrderRecord> orders;
  std::string error;
};

std::vector<OptionSpec> generate_option_specs() {
  std::vector<OptionSpec> specs = job_group_option_specs();
  specs.insert(specs.end(), {{"store", true}, {"jobs-file", true}, {"shard", true}, {"jobs", true}, {"quiet", false}});
  return specs;
}

// The sets a batch names (an upper bound: a set two groups name counts
// twice), refused above kMaxBatchSets before any list of them is built, so
// a typo like --seeds 0-999999 with many n is one line, not a run out of memory.
void check_batch_size(const std::vector<JobGroup>& groups) {
  std::uint64_t sets = 0;  // each list holds at most 10^6 values: no overflow
  for (const JobGroup& group : groups) sets += static_cast<std::uint64_t>(group.ns.size()) * group.seeds.size();
  if (sets > kMaxBatchSets)
    throw UsageError("the batch names " + std::to_string(sets) + " sets, more than the " +
                     std::to_string(kMaxBatchSets) + " one run makes; split it into several runs");
}

std::string describe_set(const Job& job, const SetRecord& record, const std::vector<PartitionRecord>& partitions) {
  std::string partitioned;
  for (const PartitionRecord& p : partitions) {
    char part[64];
    std::snprintf(part, sizeof part, " k=%u:%.3f", p.k, p.quality.delta_min_min);
    partitioned += part;
  }
  char line[512];
  std::snprintf(line, sizeof line, "n=%u seed=%llu delta_min=%.4f delta_avg=%.4f passes=%u (%s) %.2f s%s", job.n,
                static_cast<unsigned long long>(job.seed), record.quality.delta_min, record.quality.delta_avg,
                record.passes, record.stop_reason.c_str(), record.seconds,
                partitioned.empty() ? "" : (", worst subsets" + partitioned).c_str());
  return line;
}

// The help text with the jobs-file keys filled in from the parser's own
// table, so the two cannot disagree.
std::string help_text() {
  std::string keys, line;
  for (const OptionSpec& spec : job_group_option_specs()) {
    const std::string key = spec.name + (&spec == &job_group_option_specs().back() ? "" : ",");
    if (!line.empty() && line.size() + 1 + key.size() > 54) {
      keys += std::string(24, ' ') + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + key;
  }
  keys += std::string(24, ' ') + line + "\n";
  std::string help = kHelp;
  const std::string marker = "@JOBS_FILE_KEYS@\n";
  help.replace(help.find(marker), marker.size(), keys);
  return help;
}

// What one run makes, validated before the store is touched.
struct GenerateRequest {
  std::string path;
  std::vector<JobGroup> groups;
  std::vector<Job> batch;  // this shard's sets, largest first
  std::uint64_t jobs = 1;
  bool quiet = false;
  bool sharded = false;
};

GenerateRequest parse_generate(const Options& options) {
  GenerateRequest request;
  request.path = options.required("store");
  if (const auto jobs_file = options.get("jobs-file")) {
    for (const OptionSpec& spec : job_group_option_specs())
      if (options.has(spec.name))
        throw UsageError("--" + spec.name + " goes into the jobs file, not beside --jobs-file");
    request.groups = read_jobs_file(*jobs_file);
  } else {
    request.groups.push_back(parse_job_group(options));
  }
  const Shard shard = options.has("shard") ? parse_shard(*options.get("shard")) : Shard{};
  request.jobs = options.get_uint("jobs", 1);
  if (request.jobs < 1 || request.jobs > 256) throw UsageError("--jobs must be between 1 and 256");
  check_batch_size(request.groups);
  request.batch = shard_jobs(batch_jobs(request.groups), shard);
  request.quiet = options.has("quiet");
  request.sharded = options.has("shard");
  return request;
}

// The batch's sets the store lacks, still largest first so the parallel
// tail is short; `skipped` counts the others.
std::vector<Job> missing_jobs(const Store& store, const GenerateRequest& request, std::size_t& skipped) {
  std::vector<Job> todo;
  for (const Job& job : request.batch) {
    const JobGroup& group = request.groups[job.group];
    if (store.contains(group.method, job.n, job.seed, group.params_for(job.n)))
      ++skipped;
    else
      todo.push_back(job);
  }
  return todo;
}

// Makes one set with its partitions and orders (a worker thread's part);
// a failure is kept in the outcome, never thrown.
Outcome make_set(const Job& job, const JobGroup& group, BatchProgress& progress) {
  Outcome outcome{job, std::nullopt, {}, {}, {}};
  try {
    if (group.progressive && group.relax.start == ProgressiveStart::Lattice) {
      // No FPO stage: the relaxation of the jittered nested lattice is the set.
      progress.working_on(job.n, 0);
      ProgressiveSet made = make_progressive_lattice(static_cast<std::uint32_t>(job.n), job.seed, group.relax);
      GeneratedSet set;
      set.points = std::move(made.points);
      set.quality = made.quality;
      set.seconds = made.order.seconds;
      set.stop_reason = "complete";
      outcome.result = std::move(set);
      outcome.orders.push_back(std::move(made.order));
    } else {
      outcome.result = generate_set(group.method_options, job.n, job.seed,
                                    [&](const PassProgress& pass) { progress.working_on(job.n, pass.pass); });
    }
    if (group.progressive && group.relax.start == ProgressiveStart::Fpo) {
      ProgressiveSet made = make_progressive(outcome.result->points, group.relax);
      outcome.result->points = std::move(made.points);
      outcome.result->quality = made.quality;
      outcome.result->seconds += made.order.seconds;
      outcome.orders.push_back(std::move(made.order));
    }
    outcome.partitions = partition_records(outcome.result->points, group.subset_counts, group.partition_method);
  } catch (const std::exception& e) {
    outcome.result.reset();  // a set is stored with all its partitions or not at all
    outcome.error = e.what();
  }
  return outcome;
}

SetRecord record_of(const Job& job, const JobGroup& group, const GeneratedSet& result) {
  SetRecord record;
  record.method = group.method;
  record.n = job.n;
  record.seed = job.seed;
  record.params = group.params_for(job.n);
  record.generator_version = FPO_GENERATOR_VERSION;
  record.passes = result.passes;
  record.stop_reason = result.stop_reason;
  record.restarts = result.restarts;
  record.best_attempt = result.best_attempt;
  record.seconds = result.seconds;
  record.quality = result.quality;
  record.points = result.points;
  return record;
}

struct Tally {
  std::size_t generated = 0, skipped = 0, failed = 0;
};

// Stores one finished set (this thread alone touches the store) and reports it.
void store_outcome(Store& store, const GenerateRequest& request, const Outcome& outcome, const std::string& count,
                   BatchProgress& progress, Tally& tally) {
  const Job& job = outcome.job;
  const std::string which = count + "n=" + std::to_string(job.n) + " seed=" + std::to_string(job.seed);
  if (!outcome.result) {
    ++tally.failed;
    progress.finished(job.n, which + " FAILED: " + outcome.error, true);
    return;
  }
  const SetRecord record = record_of(job, request.groups[job.group], *outcome.result);
  std::int64_t set_id = 0;
  try {
    set_id = store.insert(record, outcome.partitions, outcome.orders);
  } catch (const std::exception& e) {
    progress.close();
    throw std::runtime_error("cannot write to store '" + request.path + "': " + e.what() +
                             " (nothing of this set was written; " + std::to_string(tally.generated) +
                             " sets of this run are stored, rerun to resume)");
  }
  if (set_id == 0) {
    ++tally.skipped;  // another writer stored the same set meanwhile
    progress.finished(job.n, which + " stored meanwhile by another writer", false);
    return;
  }
  ++tally.generated;
  progress.finished(job.n, count + describe_set(job, record, outcome.partitions), false);
}

}  // namespace

int run_generate(const std::vector<std::string>& given) {
  const std::vector<std::string> args = with_new_option_names(given, job_group_renamed_options(), "generate");
  const Options options(args, generate_option_specs());
  if (options.help()) {
    std::fputs(help_text().c_str(), stdout);
    return kExitOk;
  }
  const GenerateRequest request = parse_generate(options);
  Store store = Store::open(request.path, Store::Mode::CreateOrOpen);
  const auto t0 = std::chrono::steady_clock::now();
  Tally tally;
  const std::vector<Job> todo = missing_jobs(store, request, tally.skipped);
  if (!request.quiet)
    std::fprintf(stderr, "fpo generate: %zu sets to make (%zu of this %s already stored)\n", todo.size(), tally.skipped,
                 request.sharded ? "shard" : "batch");

  double total_work = 0;
  for (const Job& job : todo) total_work += BatchProgress::work_of(job.n);
  BatchProgress progress(request.quiet, isatty(STDERR_FILENO) != 0, todo.size(), total_work);
  std::mutex done_mutex;
  std::condition_variable done_ready;
  std::deque<Outcome> done;
  WorkerPool pool(request.jobs, todo.size(), [&](std::size_t i) {
    Outcome outcome = make_set(todo[i], request.groups[todo[i].group], progress);
    std::lock_guard<std::mutex> lock(done_mutex);
    done.push_back(std::move(outcome));
    done_ready.notify_one();
  });
  for (std::size_t finished = 0; finished < todo.size(); ++finished) {
    Outcome outcome;
    {
      std::unique_lock<std::mutex> lock(done_mutex);
      done_ready.wait(lock, [&] { return !done.empty(); });
      outcome = std::move(done.front());
      done.pop_front();
    }
    const std::string count = "[" + std::to_string(finished + 1) + "/" + std::to_string(todo.size()) + "] ";
    store_outcome(store, request, outcome, count, progress, tally);
  }
  progress.close();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("generated %zu sets, skipped %zu already stored, failed %zu, in %.2f s wall time, peak memory %.0f MiB\n",
              tally.generated, tally.skipped, tally.failed, wall, static_cast<double>(usage.ru_maxrss) / 1024.0);
  return finish_writing(store, "generate", tally.failed == 0 ? kExitOk : kExitFailure);
}

}  // namespace fpo::gen
