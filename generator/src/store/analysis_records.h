// SPDX-License-Identifier: GPL-3.0-or-later
// The store's analysis tables (schema version 3): spectral summaries and
// zone-plate results, plus loading the sets an analysis runs on.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "store/store.h"
#include "torus/point.h"

namespace fpo::gen {

// The sets of (method, n) for the given seeds (all stored seeds if empty), in
// seed order; for several parameter variants of one seed, the best average
// mindist. Throws StoreError naming what is missing.
std::vector<PointList> load_sets(const Store& store, const std::string& method, std::uint32_t n,
                                 const std::vector<std::uint64_t>& seeds, std::vector<std::uint64_t>* used_seeds);

struct SpectrumSummary {
  std::string method;
  std::uint32_t n = 0;
  int size = 0;
  std::size_t sets = 0;
  std::string seeds;                        // e.g. "0,1,2,3"
  std::optional<double> effective_nyquist;  // none if not reached below S/2
  double oscillation = 0;
  double oscillation_frequency = 0;
};
// Replaces the row of (method, n, size) in one transaction.
void save_spectrum_summary(Store& store, const SpectrumSummary& summary);

struct ZonePlateResult {
  std::string method;
  std::uint32_t n = 0;
  std::uint32_t spp = 0;
  std::string filter;  // "box" or "gaussian"
  int width = 0;
  double alpha = 0;
  std::size_t sets = 0;
  double mse = 0;
};
// Replaces the rows of the same keys in one transaction.
void save_zoneplate_results(Store& store, const std::vector<ZonePlateResult>& results);

// "fpo" stands for "fpo-global"; other names are taken as stored.
std::string stored_method_name(const std::string& method);

}  // namespace fpo::gen
