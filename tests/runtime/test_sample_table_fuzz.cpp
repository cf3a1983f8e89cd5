// SPDX-License-Identifier: MIT
// A bounded fuzz of fpo/sample.h: random and mutated tables through
// fpo_sample_table_check(), and every table that passes through the sample
// functions. The promise: a table that passes the check never makes a sample
// function read outside it, return a value outside [0,1) or hang, for any
// index (one at or above spp included). Each table sits at the very end of
// its memory, just before a page that is not readable, so a read past its
// end faults in every build; AddressSanitizer (scripts/test-sanitize) also
// catches reads before it. FPO_FUZZ_TABLES sets the number of tables.
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

#include "fpo/sample.h"
#include "support/split_mix64.h"

namespace {

using fpo_test::SplitMix64;

// `words` floats ending exactly where an unreadable page begins.
class GuardedTable {
 public:
  explicit GuardedTable(const std::vector<float>& words) {
    page_ = static_cast<size_t>(sysconf(_SC_PAGESIZE));
    const size_t bytes = words.size() * sizeof(float);
    data_pages_ = (bytes + page_ - 1) / page_ + 1;
    base_ = mmap(nullptr, (data_pages_ + 1) * page_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (base_ == MAP_FAILED) throw std::bad_alloc();
    char* guard = static_cast<char*>(base_) + data_pages_ * page_;
    mprotect(guard, page_, PROT_NONE);
    table_ = reinterpret_cast<float*>(guard - bytes);
    if (!words.empty()) std::memcpy(table_, words.data(), bytes);
  }
  ~GuardedTable() { munmap(base_, (data_pages_ + 1) * page_); }
  GuardedTable(const GuardedTable&) = delete;
  GuardedTable& operator=(const GuardedTable&) = delete;
  const float* data() const { return table_; }

 private:
  size_t page_ = 0, data_pages_ = 0;
  void* base_ = nullptr;
  float* table_ = nullptr;
};

struct EntrySpec {
  uint32_t spp, n, sets, flags;
};

// A valid table of `specs`: random points, n-rooks sets and exact stratum
// bounds for strata entries.
std::vector<float> valid_table(const std::vector<EntrySpec>& specs, SplitMix64& rng) {
  std::vector<float> t(FPO_SAMPLE_HEADER_WORDS + FPO_SAMPLE_ENTRY_WORDS * specs.size(), 0.0f);
  bool strata = false;
  for (size_t e = 0; e < specs.size(); ++e) {
    const EntrySpec& s = specs[e];
    float* b = &t[FPO_SAMPLE_HEADER_WORDS + FPO_SAMPLE_ENTRY_WORDS * e];
    b[0] = static_cast<float>(s.spp);
    b[1] = static_cast<float>(s.n);
    b[2] = static_cast<float>(s.sets);
    b[3] = static_cast<float>(t.size());
    b[4] = 1.0f / static_cast<float>(s.spp);
    b[5] = static_cast<float>(s.flags);
    const bool rooks = (s.flags & FPO_SAMPLE_FLAG_STRATA) != 0;
    strata = strata || rooks;
    for (uint32_t set = 0; set < s.sets; ++set) {
      std::vector<uint32_t> cols(s.n), rows(s.n);
      for (uint32_t i = 0; i < s.n; ++i) cols[i] = rows[i] = i;
      for (uint32_t i = s.n; i > 1; --i) {
        std::swap(cols[i - 1], cols[rng.next() % i]);
        std::swap(rows[i - 1], rows[rng.next() % i]);
      }
      for (uint32_t i = 0; i < s.n; ++i) {
        // Strata sets: the middle of each column and row, on the 2^-24 grid.
        const double jx = rooks ? (cols[i] + 0.5) / s.n : rng.unit(), jy = rooks ? (rows[i] + 0.5) / s.n : rng.unit();
        t.push_back(static_cast<float>(std::floor(jx * 16777216.0) / 16777216.0));
        t.push_back(static_cast<float>(std::floor(jy * 16777216.0) / 16777216.0));
      }
    }
    if (!rooks) continue;
    for (uint32_t k = 0; k < s.spp; ++k) {
      float lo = static_cast<float>(static_cast<double>(k) / s.spp);
      while (static_cast<double>(lo) * s.spp < k) lo = std::nextafter(lo, 1.0f);
      float hi = static_cast<float>(static_cast<double>(k + 1) / s.spp);
      while (static_cast<double>(hi) * s.spp >= k + 1.0) hi = std::nextafter(hi, 0.0f);
      t.push_back(lo);
      t.push_back(hi);
    }
  }
  t[0] = strata ? 2.0f : 1.0f;
  t[1] = static_cast<float>(t.size());
  t[2] = static_cast<float>(specs.size());
  t[3] = FPO_SAMPLE_ENTRY_WORDS;
  return t;
}

// Entries of random shape, ascending spp.
std::vector<EntrySpec> random_specs(SplitMix64& rng) {
  std::vector<EntrySpec> specs;
  uint32_t spp = 0;
  const uint32_t entries = 1 + static_cast<uint32_t>(rng.next() % 4);
  for (uint32_t e = 0; e < entries; ++e) {
    spp += 1 + static_cast<uint32_t>(rng.next() % 40);
    const uint32_t kind = static_cast<uint32_t>(rng.next() % 4);
    const uint32_t flags = kind == 2 ? FPO_SAMPLE_FLAG_STRATA_ALL : kind == 3 ? FPO_SAMPLE_FLAG_STRATA_PIXEL : 0u;
    const uint32_t n = flags ? spp : spp + (kind == 1 ? static_cast<uint32_t>(rng.next() % 9) : 0u);
    specs.push_back({spp, n, 1 + static_cast<uint32_t>(rng.next() % 3), flags | (n > spp ? 1u : 0u)});
  }
  return specs;
}

float edge_value(SplitMix64& rng, float original) {
  const float values[] = {0.0f,
                          1.0f,
                          2.0f,
                          -1.0f,
                          0.5f,
                          -0.0f,
                          std::numeric_limits<float>::quiet_NaN(),
                          std::numeric_limits<float>::infinity(),
                          -std::numeric_limits<float>::infinity(),
                          16777216.0f,
                          16777215.0f,
                          65536.0f,
                          65537.0f,
                          original + 1.0f,
                          original - 1.0f,
                          original * 2.0f,
                          std::nextafter(original, 2.0f),
                          std::nextafter(original, -1.0f),
                          FPO_SAMPLE_BELOW_ONE,
                          static_cast<float>(rng.unit())};
  return values[rng.next() % (sizeof values / sizeof values[0])];
}

// One to three changes: a word (mostly in the header and directory), a
// coherent change of an entry (spp with its 1/spp), or the table's length.
void mutate(std::vector<float>& t, SplitMix64& rng) {
  const int changes = 1 + static_cast<int>(rng.next() % 3);
  for (int c = 0; c < changes && !t.empty(); ++c) {
    const uint32_t entries = std::isfinite(t.size() > 2 ? t[2] : 0.0f) && t.size() > 2 && t[2] >= 1 && t[2] < 8
                                 ? static_cast<uint32_t>(t[2])
                                 : 1u;
    const size_t dir = std::min(t.size(), size_t{FPO_SAMPLE_HEADER_WORDS + FPO_SAMPLE_ENTRY_WORDS * entries});
    switch (rng.next() % 4) {
      case 0:
      case 1: {
        const size_t at = (rng.next() & 1) ? rng.next() % dir : rng.next() % t.size();
        t[at] = edge_value(rng, t[at]);
        break;
      }
      case 2: {
        const size_t b = FPO_SAMPLE_HEADER_WORDS + FPO_SAMPLE_ENTRY_WORDS * (rng.next() % entries);
        if (b + 5 >= t.size()) break;
        const uint32_t spp = 1 + static_cast<uint32_t>(rng.next() % 70);
        t[b] = static_cast<float>(spp);
        t[b + 4] = 1.0f / static_cast<float>(spp);
        if (rng.next() & 1) t[b + 1 + rng.next() % 3] = static_cast<float>(rng.next() % 80);
        break;
      }
      default: {
        const size_t cut = rng.next() % (t.size() / 4 + 1);
        if (rng.next() & 1)
          t.resize(t.size() - cut);
        else
          t.resize(t.size() + cut, static_cast<float>(rng.unit()));
        if (t.size() > 1 && (rng.next() & 1)) t[1] = static_cast<float>(t.size());
      }
    }
  }
}

bool in_unit(float x) { return x >= 0.0f && x < 1.0f; }

// Every sample function over a table that passed the check: every entry,
// a few pixels and dimensions, every index up to 2 spp + 1.
int sample_everything(const float* t) {
  int bad = 0;
  const uint32_t entries = static_cast<uint32_t>(t[2]);
  for (uint32_t e = 0; e < entries; ++e) {
    const fpo_sample_entry ent = fpo_sample_entry_at(t, e);
    if (fpo_sample_find(t, ent.spp) != static_cast<int32_t>(e)) ++bad;
    const uint32_t dims[] = {0u, 7u, FPO_SAMPLE_PIXEL_DIM};
    for (uint32_t dim : dims)
      for (uint32_t seed : {3u})
        for (uint32_t i = 0; i <= 2 * ent.spp + 1; ++i) {
          float xy[2] = {-1.0f, -1.0f};
          fpo_sample_2d(t, e, dim * 3u, seed, i, dim, seed, xy);
          const float x = fpo_sample_1d(t, e, dim * 3u, seed, i, dim, seed);
          bad += !in_unit(xy[0]) || !in_unit(xy[1]) || !in_unit(x);
        }
  }
  return bad;
}

uint32_t env_number(const char* name, uint32_t fallback) {
  const char* text = std::getenv(name);
  return text != nullptr && *text != '\0' ? static_cast<uint32_t>(std::strtoul(text, nullptr, 10)) : fallback;
}

TEST(SampleTableFuzz, APassingTableIsOnlyEverReadInsideAndEverySampleReturns) {
  const uint32_t tables = env_number("FPO_FUZZ_TABLES", 20000);
  SplitMix64 rng{0x5eed};
  uint32_t passed = 0, mutated_passed = 0, bad_samples = 0;
  for (uint32_t round = 0; round < tables; ++round) {
    std::vector<float> t = valid_table(random_specs(rng), rng);
    const bool mutated = round % 8 != 0;
    if (mutated) mutate(t, rng);
    if (mutated && round % 97 == 1) {  // a table of noise: almost always refused
      for (float& w : t) w = static_cast<float>(rng.next() % 64) * ((rng.next() & 1) ? 1.0f : 0.25f);
      if (t.size() > 1) t[1] = static_cast<float>(t.size());
    }
    const GuardedTable guarded(t);
    const int rule = fpo_sample_table_check(guarded.data(), t.size());
    ASSERT_GE(rule, 0);
    ASSERT_LE(rule, 10);
    if (!mutated) {
      ASSERT_EQ(rule, 0) << "an unmutated table failed rule " << rule;
    }
    if (rule != 0) continue;
    ++passed;
    mutated_passed += mutated;
    bad_samples += static_cast<uint32_t>(sample_everything(guarded.data()));
  }
  EXPECT_EQ(bad_samples, 0u);
  // The fuzz is only worth its time if mutated tables pass too.
  EXPECT_GT(mutated_passed, tables / 20) << passed << " of " << tables << " passed";
  EXPECT_EQ(fpo_sample_table_check(nullptr, 100), 1);
}

}  // namespace
