// SPDX-License-Identifier: MIT
// The header-only sampler specification (fpo/sample.h) on its own, without a
// store: the hash is a strong bijection, the permutation is a bijection of
// [0, l) for every l, the table check catches each broken rule, a pixel's
// samples are the whole shifted set (1D: one per stratum), and estimates are
// unbiased in every dimension and across dimensions. The C99 build of the
// header (sample_c99.c) gives the same bits as the C++ one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "fpo/sample.h"
#include "support/sample_table_builder.h"

extern "C" void fpo_test_sample_2d_c99(const float* table, uint32_t e, uint32_t px, uint32_t py, uint32_t index,
                                       uint32_t dim, uint32_t seed, float* out);
extern "C" float fpo_test_sample_1d_c99(const float* table, uint32_t e, uint32_t px, uint32_t py, uint32_t index,
                                        uint32_t dim, uint32_t seed);

namespace {

using fpo_test::SampleTable;
using fpo_test::Stats;

TEST(SampleSpec, MixIsABijectionOnASubrangeAndAvalanches) {
  // Injective on 2^20 consecutive inputs (a bijection cannot collide).
  std::vector<uint32_t> out(1u << 20);
  for (uint32_t i = 0; i < out.size(); ++i) out[i] = fpo_sample_mix(i);
  std::sort(out.begin(), out.end());
  EXPECT_EQ(std::adjacent_find(out.begin(), out.end()), out.end());

  // Flipping any input bit flips each output bit with probability ~1/2.
  double worst = 0;
  for (int in_bit = 0; in_bit < 32; ++in_bit) {
    int flips[32] = {};
    const int trials = 4096;
    for (int t = 0; t < trials; ++t) {
      const uint32_t x = fpo_sample_mix(static_cast<uint32_t>(t) * 0x9e3779b9u + 12345u);
      const uint32_t d = fpo_sample_mix(x) ^ fpo_sample_mix(x ^ (1u << in_bit));
      for (int b = 0; b < 32; ++b) flips[b] += (d >> b) & 1u;
    }
    for (int b = 0; b < 32; ++b) worst = std::max(worst, std::fabs(flips[b] / double(trials) - 0.5));
  }
  EXPECT_LT(worst, 0.04);  // 4096 trials: 3 sigma is 0.023; over 1024 pairs allow more
}

// 15.md: a weak hash correlated consecutive inputs. Keys of consecutive
// pixels and dimensions must look independent.
TEST(SampleSpec, ConsecutiveKeysAreUncorrelated) {
  auto unit = [](uint32_t h) { return (h >> 8) * 0x1p-24; };
  Stats row, dims;
  for (uint32_t px = 0; px < 100000; ++px) {
    const double a = unit(fpo_sample_pixel_key(px, 7, 3));
    const double b = unit(fpo_sample_pixel_key(px + 1, 7, 3));
    row.add((a - 0.5) * (b - 0.5) * 12.0);
    const uint32_t p = fpo_sample_pixel_key(px, px / 300, 1);
    dims.add((unit(fpo_sample_dim_key(p, 0)) - 0.5) * (unit(fpo_sample_dim_key(p, 1)) - 0.5) * 12.0);
  }
  // Correlation coefficients, each with standard error ~ 1/sqrt(1e5).
  EXPECT_LT(std::fabs(row.mean()), 3 * row.standard_error());
  EXPECT_LT(std::fabs(dims.mean()), 3 * dims.standard_error());
  EXPECT_LT(std::fabs(row.mean()), 0.01);
}

TEST(SampleSpec, PermuteIsABijectionForEveryLength) {
  std::vector<uint8_t> seen;
  for (uint32_t l = 1; l <= 1100; ++l)
    for (uint32_t key : {0u, 1u, 0xdeadbeefu, 0xffffffffu, l * 0x9e3779b9u}) {
      seen.assign(l, 0);
      for (uint32_t i = 0; i < l; ++i) {
        const uint32_t j = fpo_sample_permute(i, l, key);
        ASSERT_LT(j, l) << "l " << l << " key " << key;
        ASSERT_EQ(seen[j], 0) << "l " << l << " key " << key << " i " << i;
        seen[j] = 1;
      }
    }
  // The largest lengths, one that does not divide 2^32, with keys whose
  // rotation would wrap a uint32 sum.
  for (uint32_t l : {65521u, 65536u})
    for (uint32_t key : {0xfffffff0u, 7u}) {
      seen.assign(l, 0);
      for (uint32_t i = 0; i < l; ++i) {
        const uint32_t j = fpo_sample_permute(i, l, key);
        ASSERT_LT(j, l);
        ASSERT_EQ(seen[j], 0);
        seen[j] = 1;
      }
    }
}

// Over keys, sample i lands on each position equally often, and two keys'
// permutations pair positions independently.
TEST(SampleSpec, PermuteIsUniformOverKeys) {
  for (uint32_t l : {3u, 10u, 64u, 100u}) {
    std::vector<int> hits(l, 0);
    const int keys = 200 * static_cast<int>(l);
    Stats pair;
    for (int k = 0; k < keys; ++k) ++hits[fpo_sample_permute(1, l, fpo_sample_mix(static_cast<uint32_t>(k)))];
    for (int k = 0; k < 50000; ++k) {
      const uint32_t key = fpo_sample_mix(static_cast<uint32_t>(k));
      const double a = fpo_sample_permute(2, l, key) + 0.5;
      const double b = fpo_sample_permute(2, l, fpo_sample_mix(key)) + 0.5;
      pair.add((a / l - 0.5) * (b / l - 0.5));
    }
    double chi2 = 0;
    for (int h : hits) chi2 += (h - 200.0) * (h - 200.0) / 200.0;
    // chi-square with l - 1 degrees of freedom: mean l - 1, sd sqrt(2(l-1)).
    EXPECT_LT(chi2, (l - 1) + 5 * std::sqrt(2.0 * (l - 1)) + 10) << "l " << l;
    EXPECT_LT(std::fabs(pair.mean()), 3 * pair.standard_error() + 1e-12) << "l " << l;
  }
}

TEST(SampleSpec, TableCheckNamesEachBrokenRule) {
  SampleTable good({{4, 5, 2, false}, {8, 8, 3, false}}, 11);
  std::vector<float> t = good.words;
  ASSERT_EQ(fpo_sample_table_check(t.data(), t.size()), 0);
  EXPECT_EQ(fpo_sample_table_check(nullptr, 100), 1);
  EXPECT_EQ(fpo_sample_table_check(t.data(), 9), 1);
  auto broken = [&](size_t word, float value) {
    std::vector<float> b = good.words;
    b[word] = value;
    return fpo_sample_table_check(b.data(), b.size());
  };
  // Versions 1 to 4 are read (2: strata entries, see test_sampler_strata.cpp; 3: XOR entries, see
  // test_sampler_xor.cpp; 4: screen entries, see test_sampler_screen.cpp).
  EXPECT_EQ(broken(0, 4.0f), 0);
  EXPECT_EQ(broken(0, 5.0f), 2);
  EXPECT_EQ(broken(0, 2.5f), 2);
  EXPECT_EQ(broken(0, 0.0f), 2);
  EXPECT_EQ(broken(1, static_cast<float>(t.size() + 1)), 3);
  EXPECT_EQ(fpo_sample_table_check(t.data(), t.size() - 1), 3);
  EXPECT_EQ(broken(2, 0.0f), 4);
  EXPECT_EQ(broken(2, 1e6f), 4);
  EXPECT_EQ(broken(3, 5.0f), 4);
  EXPECT_EQ(broken(4, 2.5f), 5);                                       // spp not an integer
  EXPECT_EQ(broken(4, 0.0f), 5);                                       // spp 0
  EXPECT_EQ(broken(4 + 6, 4.0f), 6);                                   // spp not ascending
  EXPECT_EQ(broken(4 + 1, 3.0f), 6);                                   // n < spp
  EXPECT_EQ(broken(4 + 4, 0.3f), 7);                                   // not 1/spp
  EXPECT_EQ(broken(4 + 3, 2.0f), 8);                                   // points over the directory
  EXPECT_EQ(broken(4 + 6 + 3, static_cast<float>(t.size() - 10)), 8);  // past the end
  EXPECT_EQ(broken(4 + 6 + 2, 60000.0f), 8);                           // n * S beyond the table
  EXPECT_EQ(broken(4 + 6 + 2, 70000.0f), 5);                           // S above 65536
  EXPECT_EQ(broken(t.size() - 1, 1.0f), 9);
  EXPECT_EQ(broken(t.size() - 2, std::nanf("")), 9);
  EXPECT_EQ(broken(t.size() - 3, -0.25f), 9);
}

TEST(SampleSpec, FindLooksUpEverySpp) {
  SampleTable t({{1, 2, 1, true}, {3, 4, 2, true}, {4, 4, 2, false}, {9, 16, 1, true}}, 3);
  EXPECT_EQ(fpo_sample_find(t.data(), 1), 0);
  EXPECT_EQ(fpo_sample_find(t.data(), 3), 1);
  EXPECT_EQ(fpo_sample_find(t.data(), 4), 2);
  EXPECT_EQ(fpo_sample_find(t.data(), 9), 3);
  EXPECT_EQ(fpo_sample_find(t.data(), 2), -1);
  EXPECT_EQ(fpo_sample_find(t.data(), 10), -1);
  EXPECT_EQ(fpo_sample_find(t.data(), 0), -1);
  const fpo_sample_entry e = fpo_sample_entry_at(t.data(), 3);
  EXPECT_EQ(e.spp, 9u);
  EXPECT_EQ(e.n, 16u);
  EXPECT_EQ(e.sets, 1u);
  EXPECT_EQ(e.flags, static_cast<uint32_t>(FPO_SAMPLE_FLAG_PREFIX));
}

// Within one pixel and dimension, the spp 2D samples are the first spp points
// of one stored set, all shifted by one (u, v): every toroidal difference
// between two samples equals that between their points.
TEST(SampleSpec, APixelGetsOneShiftedSet) {
  const uint32_t spp = 24;
  SampleTable t({{spp, 32, 4, true}}, 5);
  for (uint32_t px = 0; px < 6; ++px)
    for (uint32_t dim = 0; dim < 4; ++dim) {
      std::vector<float> xy(2 * spp);
      for (uint32_t i = 0; i < spp; ++i) fpo_sample_2d(t.data(), 0, px, 3, i, dim, 9, &xy[2 * i]);
      // Which set and which shift: the one whose first spp points, shifted
      // by sample 0's offset, reproduce every sample.
      int matches = 0;
      for (uint32_t s = 0; s < 4; ++s)
        for (uint32_t j0 = 0; j0 < spp; ++j0) {
          const float* p = t.point(0, s, j0);
          const double du = xy[0] - p[0], dv = xy[1] - p[1];
          bool all = true;
          for (uint32_t i = 0; i < spp && all; ++i) {
            bool found = false;
            for (uint32_t j = 0; j < spp && !found; ++j) {
              const float* q = t.point(0, s, j);
              double ex = xy[2 * i] - q[0] - du, ey = xy[2 * i + 1] - q[1] - dv;
              ex -= std::round(ex);
              ey -= std::round(ey);
              found = std::fabs(ex) < 1e-6 && std::fabs(ey) < 1e-6;
            }
            all = found;
          }
          matches += all;
        }
      EXPECT_GE(matches, 1) << "px " << px << " dim " << dim;
      for (float c : xy) {
        EXPECT_GE(c, 0.0f);
        EXPECT_LT(c, 1.0f);
      }
    }
}

TEST(SampleSpec, OneDimensionalSamplesTakeOneStratumEach) {
  for (uint32_t spp : {1u, 2u, 7u, 16u, 64u}) {
    SampleTable t({{spp, spp, 2, false}}, 1);
    int off_stratum = 0;
    for (uint32_t px = 0; px < 200; ++px) {
      std::vector<int> strata(spp, 0);
      for (uint32_t i = 0; i < spp; ++i) {
        const float x = fpo_sample_1d(t.data(), 0, px, 0, i, 5, 2);
        ASSERT_GE(x, 0.0f);
        ASSERT_LT(x, 1.0f);
        ++strata[std::min<uint32_t>(spp - 1, static_cast<uint32_t>(x * static_cast<float>(spp)))];
      }
      for (int c : strata) off_stratum += c != 1;
    }
    // Rounding may move a sample within 2^-24 of an edge across it; never more.
    EXPECT_LE(off_stratum, 2) << "spp " << spp;
  }
}

// The mean over many pixels of known integrals is within 3 standard errors,
// in each dimension and for products across dimensions (independence).
TEST(SampleSpec, EstimatesAreUnbiasedAndDimensionsIndependent) {
  const uint32_t spp = 16, dims = 4, side = 96;
  SampleTable t({{spp, spp, 3, false}}, 21);
  const double pi = 3.14159265358979323846;
  // Integrands of one 2D dimension with their exact integrals.
  auto f0 = [](double x, double) { return x; };
  auto f1 = [](double x, double y) { return x * x * y; };                       // 1/6
  auto f2 = [pi](double x, double y) { return std::sin(pi * x) * (y < 0.3); };  // 0.6/pi
  Stats single[dims][3], cross[dims][dims], mixed[dims];
  for (uint32_t py = 0; py < side; ++py)
    for (uint32_t px = 0; px < side; ++px) {
      double est[dims][3] = {}, prod[dims][dims] = {}, m1d[dims] = {};
      for (uint32_t i = 0; i < spp; ++i) {
        float s[dims][2];
        float s1[dims];
        for (uint32_t d = 0; d < dims; ++d) {
          fpo_sample_2d(t.data(), 0, px, py, i, d, 77, s[d]);
          s1[d] = fpo_sample_1d(t.data(), 0, px, py, i, d + dims, 77);
          est[d][0] += f0(s[d][0], s[d][1]);
          est[d][1] += f1(s[d][0], s[d][1]);
          est[d][2] += f2(s[d][0], s[d][1]);
          m1d[d] += (s1[d] - 0.5) * (s[d][1] - 0.5);
        }
        for (uint32_t a = 0; a < dims; ++a)
          for (uint32_t b = a + 1; b < dims; ++b)
            prod[a][b] += (s[a][0] - 0.5) * (s[b][0] - 0.5) + (s[a][1] - 0.5) * (s[b][0] - 0.5);
      }
      for (uint32_t d = 0; d < dims; ++d) {
        for (int f = 0; f < 3; ++f) single[d][f].add(est[d][f] / spp);
        mixed[d].add(m1d[d] / spp);
        for (uint32_t b = d + 1; b < dims; ++b) cross[d][b].add(prod[d][b] / spp);
      }
    }
  const double exact[3] = {0.5, 1.0 / 6.0, 0.6 / pi};
  for (uint32_t d = 0; d < dims; ++d) {
    for (int f = 0; f < 3; ++f)
      EXPECT_LT(std::fabs(single[d][f].mean() - exact[f]), 3 * single[d][f].standard_error())
          << "dim " << d << " integrand " << f << " mean " << single[d][f].mean();
    EXPECT_LT(std::fabs(mixed[d].mean()), 3 * mixed[d].standard_error()) << "1D x 2D, dim " << d;
    for (uint32_t b = d + 1; b < dims; ++b)
      EXPECT_LT(std::fabs(cross[d][b].mean()), 3 * cross[d][b].standard_error())
          << "dims " << d << " x " << b << " mean " << cross[d][b].mean();
  }
}

TEST(SampleSpec, TheC99BuildGivesTheSameBits) {
  SampleTable t({{5, 8, 3, true}, {16, 16, 2, false}}, 4);
  for (uint32_t e = 0; e < 2; ++e)
    for (uint32_t px = 0; px < 16; ++px)
      for (uint32_t i = 0; i < 5; ++i)
        for (uint32_t d = 0; d < 3; ++d) {
          float a[2], b[2];
          fpo_sample_2d(t.data(), e, px, 2 * px, i, d, 1, a);
          fpo_test_sample_2d_c99(t.data(), e, px, 2 * px, i, d, 1, b);
          ASSERT_EQ(a[0], b[0]);
          ASSERT_EQ(a[1], b[1]);
          ASSERT_EQ(fpo_sample_1d(t.data(), e, px, 2 * px, i, d, 1),
                    fpo_test_sample_1d_c99(t.data(), e, px, 2 * px, i, d, 1));
        }
}

// Pinned values: a port (Python, a shader) must reproduce them; a change
// here changes every renderer's sample pattern.
TEST(SampleSpec, PinnedValues) {
  EXPECT_EQ(fpo_sample_mix(0u), 0u);
  EXPECT_EQ(fpo_sample_mix(1u), 0x042741d6u);
  EXPECT_EQ(fpo_sample_pixel_key(0, 0, 0), 0x21bfa39au);
  EXPECT_EQ(fpo_sample_pixel_key(17, 4, 1234), 0x0fd21793u);
  EXPECT_EQ(fpo_sample_dim_key(0x0fd21793u, 3), 0x9b1912d1u);
  EXPECT_EQ(fpo_sample_permute(5, 24, 0x12345678u), 4u);
}

}  // namespace
