// SPDX-License-Identifier: MIT
// Test support for the sampler: tables of the documented layout (fpo/sample.h)
// built from deterministic random points, and a running mean with its
// standard error.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "fpo/sample.h"

namespace fpo_test {

struct TableEntry {
  uint32_t spp;
  uint32_t n;
  uint32_t sets;
  bool prefix;  // FPO_SAMPLE_FLAG_PREFIX
};

// A valid table whose points come from an LCG seeded by `seed`.
struct SampleTable {
  SampleTable(const std::vector<TableEntry>& entries, uint64_t seed) {
    const size_t dir = FPO_SAMPLE_HEADER_WORDS + FPO_SAMPLE_ENTRY_WORDS * entries.size();
    words.assign(dir, 0.0f);
    words[0] = 1.0f;  // no strata entries: version 1
    words[2] = static_cast<float>(entries.size());
    words[3] = FPO_SAMPLE_ENTRY_WORDS;
    uint64_t s = seed * 0x9e3779b97f4a7c15ULL + 1;
    for (size_t e = 0; e < entries.size(); ++e) {
      const TableEntry& en = entries[e];
      float* b = &words[FPO_SAMPLE_HEADER_WORDS + FPO_SAMPLE_ENTRY_WORDS * e];
      b[0] = static_cast<float>(en.spp);
      b[1] = static_cast<float>(en.n);
      b[2] = static_cast<float>(en.sets);
      b[3] = static_cast<float>(words.size());
      b[4] = 1.0f / static_cast<float>(en.spp);
      b[5] = en.prefix ? static_cast<float>(FPO_SAMPLE_FLAG_PREFIX) : 0.0f;
      for (size_t c = 0; c < 2 * size_t{en.n} * en.sets; ++c) {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        words.push_back(static_cast<float>(s >> 40) * 0x1p-24f);
      }
    }
    words[1] = static_cast<float>(words.size());
  }
  const float* data() const { return words.data(); }
  const float* point(uint32_t e, uint32_t set, uint32_t i) const {
    const fpo_sample_entry en = fpo_sample_entry_at(words.data(), e);
    return words.data() + en.offset + 2 * (size_t{set} * en.n + i);
  }
  std::vector<float> words;
};

// Mean and standard error of the mean (Welford).
class Stats {
 public:
  void add(double x) {
    ++n_;
    const double d = x - mean_;
    mean_ += d / static_cast<double>(n_);
    m2_ += d * (x - mean_);
  }
  double mean() const { return mean_; }
  double variance() const { return n_ > 1 ? m2_ / static_cast<double>(n_ - 1) : 0.0; }
  double standard_error() const { return std::sqrt(variance() / static_cast<double>(n_)); }
  size_t count() const { return n_; }

 private:
  size_t n_ = 0;
  double mean_ = 0, m2_ = 0;
};

}  // namespace fpo_test
