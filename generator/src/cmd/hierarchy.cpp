// SPDX-License-Identifier: GPL-3.0-or-later
// fpo hierarchy: hierarchical partitions of stored sets for screen-space sampling.
#include <chrono>
#include <cstdio>

#include "cmd/cli.h"
#include "store/hierarchy_records.h"
#include "store/store.h"

namespace fpo::gen {

namespace {

constexpr const char* kHelp = R"(usage: fpo hierarchy --store PATH --tile T --spp L [--n N] [--method M]
                     [--partition-method P] [--seeds LIST] [--quiet]

Orders every stored set of n = T^2 * L points for a tile of T x T pixels with
L samples each (docs/internals/screen-space.md): for every level j, each
aligned block of 4^j * L consecutive points (an aligned 2^j x 2^j block of
pixels in Morton order) is a well-spaced subset. The set is split into 4
well-spaced subsets, each of those into 4, down to L points. Stores the order
with the exact statistics of every level (view hierarchy_quality); the
points do not move. A hierarchy already stored is skipped.

options:
  --store PATH          an existing store (upgraded if older)
  --tile T              pixels per tile side: a power of two (8, 16, 32, 64, ...)
  --spp L               samples per pixel, at least 1
  --n N                 the set size; must equal T^2 * L (default: T^2 * L)
  --method M            only the sets of this method, e.g. fpo-global (default: all)
  --partition-method P  the partitioner of each 4-way split: refined (default:
                        greedy, then exchanges that raise the worst subset)
                        or greedy (faster, much worse last subsets)
  --seeds LIST          only the sets of these seeds (default: all)
  --quiet               no line per set
  --help                this text
)";

struct HierarchyRequest {
  std::uint32_t tile = 0;
  std::uint32_t spp = 0;
  PartitionMethod method = PartitionMethod::Refined;
  StoredSetSelection selection;
};

HierarchyRequest parse_request(const Options& options) {
  HierarchyRequest request;
  const std::uint64_t tile = options.get_uint("tile", 0);
  const std::uint64_t spp = options.get_uint("spp", 0);
  if (!options.has("tile")) throw UsageError("--tile is required");
  if (!options.has("spp")) throw UsageError("--spp is required");
  const std::uint64_t n = options.get_uint("n", tile * tile * spp);
  const std::string problem = hierarchy_problem(n, tile, spp);
  if (!problem.empty()) throw UsageError(problem);
  request.tile = static_cast<std::uint32_t>(tile);
  request.spp = static_cast<std::uint32_t>(spp);
  try {
    request.method = parse_partition_method(options.get("partition-method").value_or("refined"));
    if (options.has("seeds")) request.selection.seeds = options.get_list("seeds");
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  request.selection.ns = {n};
  request.selection.method = options.get("method");
  return request;
}

}  // namespace

int run_hierarchy(const std::vector<std::string>& args) {
  const Options options(args, {{"store", true},
                               {"tile", true},
                               {"spp", true},
                               {"n", true},
                               {"method", true},
                               {"partition-method", true},
                               {"seeds", true},
                               {"quiet", false}});
  if (options.help()) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  const std::string path = options.required("store");
  const HierarchyRequest request = parse_request(options);
  const std::vector<SetRecord> sets = find_stored_sets(path, request.selection, "hierarchy");
  if (sets.empty()) return kExitUsage;

  Store store = Store::open(path, Store::Mode::CreateOrOpen);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string name = partition_method_name(request.method);
  std::size_t written = 0;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const SetRecord& set = sets[i];
    if (contains_hierarchy(store, set.set_id, request.tile, request.spp, name, partition_params_json(request.method)))
      continue;
    Hierarchy h = make_hierarchy(set.points, request.tile, request.spp, request.method);
    if (!options.has("quiet")) {
      std::fprintf(stderr, "[%zu/%zu] set %lld %s n=%u seed=%llu (%.2f s):", i + 1, sets.size(),
                   static_cast<long long>(set.set_id), set.method.c_str(), set.n,
                   static_cast<unsigned long long>(set.seed), h.seconds);
      for (const HierarchyLevel& l : h.levels)
        std::fprintf(stderr, " L%u worst %.3f mean %.3f;", l.level, l.delta_min_worst, l.delta_min_mean);
      std::fputc('\n', stderr);
    }
    written += insert_hierarchy(store, hierarchy_record(set.set_id, std::move(h), request.method)) ? 1 : 0;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("ordered %zu sets for %ux%u tiles of %u spp (%s): %zu hierarchies written, in %.2f s wall time\n",
              sets.size(), request.tile, request.tile, request.spp, name.c_str(), written, wall);
  return finish_writing(store, "hierarchy", kExitOk);
}

}  // namespace fpo::gen
