// SPDX-License-Identifier: GPL-3.0-or-later
// fpo stratification: exact n-rooks / net flags and irregularity measures of
// the stored sets, into table set_stratification (schema v4).
#include "measures/stratification.h"

#include <cstdio>
#include <fstream>

#include "cmd/cli.h"
#include "measures/irregularity.h"
#include "store/sqlite_statement.h"
#include "store/stratification_records.h"

namespace fpo::gen {

namespace {

constexpr const char* kHelp = R"(usage: fpo stratification --store PATH

For every stored set without a row in set_stratification, checks exactly
whether it is n-rooks in x and in y (one point in each 1/n column, row) and a
(0,m,2)-net in base 2, and measures its hexatic order psi6 (global and local,
6 nearest neighbours) and its spectrum's largest peak over the ring average
(periodogram of size S = 4 sqrt(n) rounded up to even, 16..256). Then prints
the view stratification_summary (docs/stratified.md, data-schema/README.md).

options:
  --store PATH   an existing store (upgraded if older)
  --help         this text
)";

}  // namespace

int run_stratification(const std::vector<std::string>& args) {
  const Options options(args, {{"store", true}});
  if (options.help()) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  const std::string path = options.required("store");
  if (!std::ifstream(path)) throw StoreError("no store at '" + path + "'");
  Store store = Store::open(path, Store::Mode::CreateOrOpen);
  std::size_t measured = 0;
  for (const std::int64_t id : sets_without_stratification(store)) {
    const std::optional<SetRecord> set = store.find(id);
    if (!set) continue;
    StratificationRecord r;
    r.set_id = id;
    r.stratified_x = analysis::is_stratified_x(set->points);
    r.stratified_y = analysis::is_stratified_y(set->points);
    r.net = analysis::is_dyadic_net(set->points);
    if (set->points.size() >= 7) {
      const analysis::HexaticOrder order = analysis::hexatic_order(set->points);
      r.psi6 = order.global;
      r.psi6_local = order.local;
    }
    r.spectrum_size = analysis::spectrum_peak_size(set->points.size());
    r.spectrum_peak = analysis::spectrum_peak_ratio(set->points, r.spectrum_size);
    save_stratification(store, r);
    ++measured;
  }
  std::printf("measured %zu sets\n", measured);
  std::printf("%-14s %6s %4s %9s %9s %9s %7s %7s %8s %3s %3s %3s %9s\n", "method", "n", "sets", "delta_X", "worst",
              "delta_avg", "psi6", "psi6_l", "peak", "sx", "sy", "net", "seconds");
  Statement view(store.db(),
                 "SELECT method, n, sets, delta_min, delta_min_worst, delta_avg, psi6, psi6_local, spectrum_peak, "
                 "stratified_x, stratified_y, net, seconds FROM stratification_summary");
  while (view.step())
    std::printf("%-14s %6lld %4lld %9.4f %9.4f %9.4f %7.3f %7.3f %8.2f %3lld %3lld %3lld %9.3f\n", view.text(0).c_str(),
                static_cast<long long>(view.int64(1)), static_cast<long long>(view.int64(2)), view.real(3),
                view.real(4), view.real(5), view.real(6), view.real(7), view.real(8),
                static_cast<long long>(view.int64(9)), static_cast<long long>(view.int64(10)),
                static_cast<long long>(view.int64(11)), view.real(12));
  return kExitOk;
}

}  // namespace fpo::gen
