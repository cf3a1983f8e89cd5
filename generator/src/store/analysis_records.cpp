// SPDX-License-Identifier: GPL-3.0-or-later
#include "store/analysis_records.h"

#include <sqlite3.h>

#include <algorithm>
#include <map>

#include "store/sqlite_statement.h"
#include "store/utc_time.h"
#include "store/version.h"

namespace fpo::gen {

std::string stored_method_name(const std::string& method) { return method == "fpo" ? "fpo-global" : method; }

std::vector<PointList> load_sets(const Store& store, const std::string& method, std::uint32_t n,
                                 const std::vector<std::uint64_t>& seeds, std::vector<std::uint64_t>* used_seeds) {
  std::vector<std::uint64_t> wanted = seeds;
  if (wanted.empty()) {
    for (const SetRecord& row : store.list())
      if (row.method == method && row.n == n) wanted.push_back(row.seed);
    std::sort(wanted.begin(), wanted.end());
    wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
    if (wanted.empty())
      throw StoreError("no " + method + " set with n = " + std::to_string(n) + " in '" + store.path() + "'");
  }
  std::vector<PointList> sets;
  for (const std::uint64_t seed : wanted) {
    std::optional<SetRecord> set = store.find(method, n, seed);
    if (!set)
      throw StoreError("no " + method + " set with n = " + std::to_string(n) + ", seed = " + std::to_string(seed) +
                       " in '" + store.path() + "'");
    sets.push_back(std::move(set->points));
  }
  if (used_seeds) *used_seeds = wanted;
  return sets;
}

void save_spectrum_summary(Store& store, const SpectrumSummary& s) {
  Transaction transaction(store.db());
  {
    Statement insert(store.db(),
                     "INSERT OR REPLACE INTO spectrum_summary (method, n, size, sets, seeds, effective_nyquist, "
                     "oscillation, oscillation_frequency, generator_version, created_at) "
                     "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)");
    insert.bind(1, s.method)
        .bind(2, std::int64_t{s.n})
        .bind(3, std::int64_t{s.size})
        .bind(4, static_cast<std::int64_t>(s.sets))
        .bind(5, s.seeds);
    if (s.effective_nyquist) insert.bind(6, *s.effective_nyquist);
    insert.bind(7, s.oscillation)
        .bind(8, s.oscillation_frequency)
        .bind(9, std::string_view(FPO_GENERATOR_VERSION))
        .bind(10, std::string_view(utc_now_iso8601()));
    insert.step();
  }
  transaction.commit();
}

void save_zoneplate_results(Store& store, const std::vector<ZonePlateResult>& results) {
  Transaction transaction(store.db());
  {
    Statement insert(store.db(),
                     "INSERT OR REPLACE INTO zoneplate_result (method, n, spp, filter, width, alpha, sets, mse, "
                     "generator_version, created_at) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)");
    for (const ZonePlateResult& r : results) {
      insert.reset();
      insert.bind(1, r.method)
          .bind(2, std::int64_t{r.n})
          .bind(3, std::int64_t{r.spp})
          .bind(4, r.filter)
          .bind(5, std::int64_t{r.width})
          .bind(6, r.alpha)
          .bind(7, static_cast<std::int64_t>(r.sets))
          .bind(8, r.mse)
          .bind(9, std::string_view(FPO_GENERATOR_VERSION))
          .bind(10, std::string_view(utc_now_iso8601()));
      insert.step();
    }
  }
  transaction.commit();
}

}  // namespace fpo::gen
