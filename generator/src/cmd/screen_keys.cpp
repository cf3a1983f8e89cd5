// SPDX-License-Identifier: GPL-3.0-or-later
// fpo screen-keys: optimises the screen-space sampler's per-pixel key tiles
// (analysis/render_screen_keys.h) over a store's sets of n = spp and stores
// them (schema version 5, tables screen_keys and screen_keys_set), where the
// runtime's sampler reads them (fpo_sampler_options.screen).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "analysis/render_screen_keys.h"
#include "cmd/cli.h"
#include "store/sqlite_statement.h"
#include "store/store.h"
#include "store/utc_time.h"
#include "store/version.h"

namespace fpo::gen {

namespace {

constexpr const char* kHelp = R"(usage: fpo screen-keys --store PATH --spp LIST [--method M] [--tile T]
                       [--shift xor|toroidal] [--integrands K] [--sweeps N]
                       [--seed X] [--quiet]

Optimises, for each spp, a T x T tile of per-pixel keys (which stored set of
n = spp points, and an offset) so that neighbouring pixels' errors cancel
(blue-noise error in screen space; docs/internals/screen-space.md), and
stores it with its candidate sets (tables screen_keys, screen_keys_set). The
runtime's sampler serves it with screen = FPO_SCREEN_KEYS (docs/sampler.md).
spp 1 needs no stored set (the single point). Every spp's sets must be in
the store, else nothing is written; all tiles are written in one
transaction. A tile already stored (same method, spp, tile, shift and
options) is skipped. Progress on stderr.

options:
  --store PATH          an existing store (upgraded if older)
  --spp LIST            samples per pixel, as fpo generate's --n (1,2,4,8,16)
  --method M            the candidate sets' method (default fpo-net)
  --tile T              the tile side, a power of two in [4, 256] (default 64)
  --shift S             xor (digital shift, keeps base-2 nets nets; the
                        default for fpo-net) or toroidal (the default otherwise)
  --integrands K        test half-planes the keys are optimised on (default 1024)
  --sweeps N            annealing proposals per pixel (default 200)
  --seed X              the optimiser's seed (default 0)
  --quiet               no line per spp
  --help                this text
)";

struct KeyJob {
  std::uint32_t spp = 0;
  std::vector<std::int64_t> set_ids;  // key order; empty for spp 1
  std::vector<PointList> sets;        // the candidates (spp 1: the point (0, 0))
};

std::string params_json(const analysis::ScreenKeysOptions& o) {
  char text[160];
  std::snprintf(text, sizeof text, "{\"integrands\":%u,\"seed\":%llu,\"sigma\":%g,\"sweeps\":%g}", o.integrands,
                static_cast<unsigned long long>(o.seed), o.sigma, o.sweeps);
  return text;
}

// The candidate sets of every spp, read without writing; a missing spp is a
// one-line StoreError naming the fpo generate command.
std::vector<KeyJob> find_candidates(const std::string& path, const std::string& method,
                                    const std::vector<std::uint64_t>& spps) {
  const Store store = Store::open(path, Store::Mode::Inspect);
  const std::vector<SetRecord> listed = store.list();
  std::vector<KeyJob> jobs;
  for (const std::uint64_t spp : spps) {
    KeyJob job;
    job.spp = static_cast<std::uint32_t>(spp);
    if (spp == 1) {
      job.sets.push_back(PointList{Point2{}});
    } else {
      for (const SetRecord& row : listed)
        if (row.method == method && row.n == spp) job.set_ids.push_back(row.set_id);
      if (job.set_ids.empty())
        throw StoreError("no " + method + " set with n = " + std::to_string(spp) + " in '" + path +
                         "' (fpo generate --store " + path + " --n " + std::to_string(spp) +
                         (method == "fpo-global" ? std::string() : " --method " + method) + ")");
      if (job.set_ids.size() > 65536) throw StoreError("more than 65536 candidate sets of n = " + std::to_string(spp));
      for (const std::int64_t id : job.set_ids) job.sets.push_back(store.find(id)->points);
    }
    jobs.push_back(std::move(job));
  }
  return jobs;
}

// The keys as the store keeps them: per pixel uint16 set, uint32 x digits,
// uint32 y digits, little-endian.
std::string encode_keys(const std::vector<analysis::ScreenKey>& keys) {
  std::string blob;
  blob.reserve(keys.size() * 10);
  const auto put = [&blob](std::uint64_t v, int bytes) {
    for (int b = 0; b < bytes; ++b) blob.push_back(static_cast<char>((v >> (8 * b)) & 0xffu));
  };
  for (const analysis::ScreenKey& k : keys) {
    put(k.set, 2);
    put(static_cast<std::uint32_t>(std::min(std::floor(k.offset.x * 0x1p32), 0x1p32 - 1)), 4);
    put(static_cast<std::uint32_t>(std::min(std::floor(k.offset.y * 0x1p32), 0x1p32 - 1)), 4);
  }
  return blob;
}

// The held-out check: the keys' blurred energy on another bank, and that of
// the same keys shuffled over the tile (the same per-pixel errors, no arrangement).
std::pair<double, double> held_out(const KeyJob& job, const std::vector<analysis::ScreenKey>& keys,
                                   analysis::ScreenKeysOptions o) {
  o.seed = o.seed * 2654435761u + 0x4e1d;  // a bank the optimiser never saw
  std::vector<analysis::ScreenKey> shuffled = keys;
  std::mt19937_64 rng(o.seed);
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  return {analysis::screen_keys_objective(job.sets, keys, o), analysis::screen_keys_objective(job.sets, shuffled, o)};
}

struct KeyRow {
  const KeyJob* job = nullptr;
  std::vector<analysis::ScreenKey> keys;
  double objective = 0, shuffled = 0, seconds = 0;
};

bool already_stored(const Store& store, const std::string& method, std::uint32_t spp,
                    const analysis::ScreenKeysOptions& o, const std::string& shift) {
  Statement q(store.db(),
              "SELECT count(*) FROM screen_keys WHERE method = ?1 AND n = ?2 AND tile = ?3 AND shift = ?4 AND "
              "params = ?5");
  q.bind(1, std::string_view(method))
      .bind(2, std::int64_t{spp})
      .bind(3, std::int64_t{o.tile})
      .bind(4, std::string_view(shift))
      .bind(5, std::string_view(params_json(o)));
  return q.step() && q.int64(0) > 0;
}

void write_rows(Store& store, const std::string& method, const std::string& shift, const analysis::ScreenKeysOptions& o,
                const std::vector<KeyRow>& rows) {
  Transaction transaction(store.db());
  const std::string now = utc_now_iso8601();
  for (const KeyRow& row : rows) {
    const std::string blob = encode_keys(row.keys);
    Statement insert(store.db(),
                     "INSERT INTO screen_keys (method, n, tile, shift, set_count, params, objective, "
                     "objective_shuffled, generator_version, seconds, created_at, keys) "
                     "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12)");
    insert.bind(1, std::string_view(method))
        .bind(2, std::int64_t{row.job->spp})
        .bind(3, std::int64_t{o.tile})
        .bind(4, std::string_view(shift))
        .bind(5, static_cast<std::int64_t>(row.job->sets.size()))
        .bind(6, std::string_view(params_json(o)))
        .bind(7, row.objective)
        .bind(8, row.shuffled)
        .bind(9, std::string_view(FPO_GENERATOR_VERSION))
        .bind(10, row.seconds)
        .bind(11, std::string_view(now))
        .bind_blob(12, blob.data(), blob.size());
    insert.step();
    const std::int64_t keys_id = sqlite3_last_insert_rowid(store.db());
    for (std::size_t p = 0; p < row.job->set_ids.size(); ++p) {
      Statement member(store.db(), "INSERT INTO screen_keys_set (keys_id, position, set_id) VALUES (?1, ?2, ?3)");
      member.bind(1, keys_id).bind(2, static_cast<std::int64_t>(p)).bind(3, row.job->set_ids[p]);
      member.step();
    }
  }
  transaction.commit();
}

analysis::ScreenKeysOptions parse_key_options(const Options& options, const std::string& method, std::string& shift) {
  analysis::ScreenKeysOptions o;
  o.tile = static_cast<std::uint32_t>(options.get_uint("tile", 64));
  if (o.tile < 4 || o.tile > 256 || (o.tile & (o.tile - 1)) != 0)
    throw UsageError("--tile must be a power of two in [4, 256]");
  o.integrands = static_cast<std::uint32_t>(options.get_uint("integrands", 1024));
  if (o.integrands == 0 || o.integrands > 65536) throw UsageError("--integrands must be in 1 .. 65536");
  o.sweeps = options.get_double("sweeps").value_or(200);
  if (!(o.sweeps >= 0 && o.sweeps <= 1e6)) throw UsageError("--sweeps must be in 0 .. 1e6");
  o.seed = options.get_uint("seed", 0);
  shift = options.get("shift").value_or(method == "fpo-net" ? "xor" : "toroidal");
  if (shift != "xor" && shift != "toroidal") throw UsageError("--shift must be xor or toroidal");
  o.shift = shift == "xor" ? analysis::ScreenKeyShift::Xor : analysis::ScreenKeyShift::Toroidal;
  return o;
}

}  // namespace

int run_screen_keys(const std::vector<std::string>& args) {
  const Options options(args, {{"store", true},
                               {"spp", true},
                               {"method", true},
                               {"tile", true},
                               {"shift", true},
                               {"integrands", true},
                               {"sweeps", true},
                               {"seed", true},
                               {"quiet", false}});
  if (options.help()) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  const std::string path = options.required("store");
  const std::string method = options.get("method").value_or("fpo-net");
  std::vector<std::uint64_t> spps = options.get_list("spp");
  if (spps.empty()) throw UsageError("--spp is required");
  for (const std::uint64_t spp : spps)
    if (spp == 0 || spp > 65536) throw UsageError("--spp values must be in 1 .. 65536");
  std::sort(spps.begin(), spps.end());
  spps.erase(std::unique(spps.begin(), spps.end()), spps.end());
  std::string shift;
  const analysis::ScreenKeysOptions o = parse_key_options(options, method, shift);

  const std::vector<KeyJob> jobs = find_candidates(path, method, spps);
  Store store = Store::open(path, Store::Mode::CreateOrOpen);
  std::vector<KeyRow> rows;
  for (const KeyJob& job : jobs) {
    if (already_stored(store, method, job.spp, o, shift)) {
      if (!options.has("quiet")) std::fprintf(stderr, "spp %u: already stored, skipped\n", job.spp);
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    KeyRow row;
    row.job = &job;
    row.keys = analysis::optimise_screen_keys(job.sets, o).keys;
    row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::tie(row.objective, row.shuffled) = held_out(job, row.keys, o);
    if (!options.has("quiet"))
      std::fprintf(stderr, "spp %u: %zu sets, held-out blurred energy %.3g (shuffled %.3g, ratio %.2f), %.1f s\n",
                   job.spp, job.sets.size(), row.objective, row.shuffled, row.objective / row.shuffled, row.seconds);
    rows.push_back(std::move(row));
  }
  if (!rows.empty()) {
    store.prepare_to_write();
    write_rows(store, method, shift, o, rows);
  }
  std::printf("screen keys (%s, %s, tile %u): %zu written, %zu already stored\n", method.c_str(), shift.c_str(), o.tile,
              rows.size(), jobs.size() - rows.size());
  return finish_writing(store, "screen-keys", kExitOk);
}

}  // namespace fpo::gen
