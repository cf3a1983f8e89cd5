// SPDX-License-Identifier: MIT
// Screen-space keys (fpo_sampler_options.screen = FPO_SCREEN_KEYS, entry
// flag FPO_SAMPLE_FLAG_SCREEN, fpo/sample.h "Screen-space keys"): every
// sample uniform over seeds, deterministic, the library, the header (C++ and
// C99), PixelSampler and the formulas written out here again agree bit for
// bit, the frame index, the refusals (no key tile, bad options, damaged
// tiles, bad table entries), XOR keys keep nets nets, and the point of it
// all: with optimised keys (fpo screen-keys) the blurred error of a
// screen-coherent image is below the keyless sampler's.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "fpo/fpo.h"
#include "fpo/fpo.hpp"
#include "fpo/sample.h"
#include "support/cli_runner.h"
#include "support/runtime_store_builder.h"
#include "support/split_mix64.h"
#include "support/test_helpers.h"

extern "C" void fpo_test_sample_2d_frame_c99(const float* table, uint32_t e, uint32_t px, uint32_t py, uint32_t index,
                                             uint32_t dim, uint32_t seed, uint32_t frame, float* out);

namespace {

constexpr uint32_t kPixelDim = FPO_SAMPLE_PIXEL_DIM;

// A base-2 (0,w,2)-net of n = 2^w points: Hammersley's strata (i, reverse(i)),
// each XOR-scrambled, in a random order, each point inside its 1/n x 1/n cell.
std::vector<double> net_points(uint32_t n, uint64_t seed) {
  uint32_t w = 0;
  while ((1u << w) < n) ++w;
  fpo_test::SplitMix64 rng{seed * 11 + n};
  const uint32_t rx = static_cast<uint32_t>(rng.next()) & (n - 1), ry = static_cast<uint32_t>(rng.next()) & (n - 1);
  const std::vector<uint32_t> order = fpo_rt::permutation_for(n, seed + 3);
  std::vector<double> pts(2 * size_t{n});
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t j = order[i];
    uint32_t rev = 0;
    for (uint32_t b = 0; b < w; ++b) rev |= ((j >> b) & 1u) << (w - 1 - b);
    pts[2 * i] = ((j ^ rx) + 0.02 + 0.96 * rng.unit()) / n;
    pts[2 * i + 1] = ((rev ^ ry) + 0.02 + 0.96 * rng.unit()) / n;
  }
  return pts;
}

bool is_net(const float* xy, uint32_t n) {
  uint32_t w = 0;
  while ((1u << w) < n) ++w;
  for (uint32_t a = 0; a <= w; ++a) {
    std::vector<int> seen(n, 0);
    for (uint32_t i = 0; i < n; ++i) {
      const auto cx = static_cast<uint32_t>(std::floor(static_cast<double>(xy[2 * i]) * (1u << a)));
      const auto cy = static_cast<uint32_t>(std::floor(static_cast<double>(xy[2 * i + 1]) * (1u << (w - a))));
      if (seen[(cx << (w - a)) | cy]++ != 0) return false;
    }
  }
  return true;
}

std::string hex_of(const std::string& bytes) {
  static const char* const kHex = "0123456789abcdef";
  std::string out;
  for (const char c : bytes) {
    const auto b = static_cast<unsigned char>(c);
    out += {kHex[b >> 4], kHex[b & 15]};
  }
  return out;
}

// A key tile of random keys (set = hash mod S, digits hashed) over the sets
// of (method, n) in seed order, written as fpo screen-keys writes it.
void add_random_tile(fpo_rt::StoreBuilder& b, int64_t keys_id, const std::string& method, uint32_t n, uint32_t tile,
                     const std::string& shift, uint32_t sets, uint64_t seed) {
  fpo_test::SplitMix64 rng{seed};
  std::string keys;
  for (uint32_t r = 0; r < tile * tile; ++r) {
    const uint64_t set = rng.next() % sets, x = rng.next(), y = rng.next();
    for (int i = 0; i < 2; ++i) keys.push_back(static_cast<char>(set >> (8 * i)));
    for (int i = 0; i < 4; ++i) keys.push_back(static_cast<char>(x >> (8 * i)));
    for (int i = 0; i < 4; ++i) keys.push_back(static_cast<char>(y >> (8 * i)));
  }
  b.exec(
      "INSERT INTO screen_keys (keys_id, method, n, tile, shift, set_count, params, objective, "
      "objective_shuffled, generator_version, seconds, created_at, keys) VALUES (" +
      std::to_string(keys_id) + ", '" + method + "', " + std::to_string(n) + ", " + std::to_string(tile) + ", '" +
      shift + "', " + std::to_string(sets) + ", '{}', 0.1, 0.2, 'test', 0.1, '2024-01-01T00:00:00Z', X'" +
      hex_of(keys) + "')");
  if (n >= 2)
    b.exec("INSERT INTO screen_keys_set (keys_id, position, set_id) SELECT " + std::to_string(keys_id) +
           ", seed, set_id FROM point_set WHERE method = '" + method + "' AND n = " + std::to_string(n));
}

// fpo-net sets of n = 4, 16 (3 seeds each) and 32 (no keys); fpo-global
// sets of n = 8 (2 seeds). Key tiles: fpo-net 1 (T 8), 4 (T 16), 16 (T 8),
// xor; fpo-global 8 (T 4), toroidal.
class ScreenTest : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fpo_test::TempDir;
    fpo_rt::StoreBuilder b(dir_->file("s.fpo"));
    b.exec("BEGIN");
    for (uint32_t n : {4u, 16u, 32u})
      for (int64_t seed = 0; seed < 3; ++seed) b.add_points(net_points(n, 20 + seed), seed, "fpo-net");
    for (int64_t seed = 0; seed < 2; ++seed) b.add_points(fpo_rt::points_for(8, 40 + seed), seed, "fpo-global");
    add_random_tile(b, 1, "fpo-net", 1, 8, "xor", 1, 1);
    add_random_tile(b, 2, "fpo-net", 4, 16, "xor", 3, 2);
    add_random_tile(b, 3, "fpo-net", 16, 8, "xor", 3, 3);
    add_random_tile(b, 4, "fpo-global", 8, 4, "toroidal", 2, 4);
    b.exec("COMMIT");
  }
  static void TearDownTestSuite() { delete dir_; }
  void SetUp() override { store_ = fpo::Store::open(dir_->file("s.fpo")); }

  static fpo::SamplerOptions keys(uint32_t spp, const char* method = nullptr) {
    fpo::SamplerOptions o(spp);
    o.screen(FPO_SCREEN_KEYS).seed(5);
    if (method != nullptr) o.method(method);
    return o;
  }

  static fpo_test::TempDir* dir_;
  fpo::Store store_;
};
fpo_test::TempDir* ScreenTest::dir_ = nullptr;

// The sample written out from sample.h's text ("Screen-space keys"), with
// the header's hash, keys and permute (unchanged from the keyless sampler).
void reference_sample(const float* table, uint32_t px, uint32_t py, uint32_t index, uint32_t dim, uint32_t seed,
                      uint32_t frame, float* out) {
  const fpo_sample_entry ent = fpo_sample_entry_at(table, 0);
  const uint32_t G = 0x9e3779b9u, K = ent.offset + 2 * ent.n * ent.sets, T = static_cast<uint32_t>(table[K]);
  uint32_t t = 0;
  while ((1u << t) < T) ++t;
  const uint32_t sk = fpo_sample_mix(seed + G);
  const uint32_t look = fpo_sample_dim_key(fpo_sample_mix(sk ^ 0x2545f491u), dim);
  const uint32_t lx = (px + (look & 0xffu)) % T, ly = (py + ((look >> 16) & 0xffu)) % T;
  const float* rec = table + K + 1 + 3 * (ly * T + lx);
  const auto s = static_cast<uint32_t>(rec[0]), ox = static_cast<uint32_t>(rec[1]), oy = static_cast<uint32_t>(rec[2]);
  const uint32_t fk = fpo_sample_mix(fpo_sample_mix(sk ^ 0x5cee5ceeu) ^ (frame + 5u * G));
  const uint32_t gh = fpo_sample_dim_key(fpo_sample_pixel_key_seeded(fk, px >> t, py >> t), dim);
  const uint32_t gx = fpo_sample_mix(gh ^ 0x68e31da4u) >> 8, gy = fpo_sample_mix(gh ^ 0xb5297a4du) >> 8;
  const uint32_t h = fpo_sample_dim_key(fpo_sample_pixel_key(px, py, seed), dim);
  const float* p = table + ent.offset + 2 * (s * ent.n + fpo_sample_permute(index, ent.spp, h));
  const auto x0 = static_cast<uint32_t>(std::ldexp(static_cast<double>(p[0]), 24));
  const auto y0 = static_cast<uint32_t>(std::ldexp(static_cast<double>(p[1]), 24));
  const bool digital = (ent.flags & FPO_SAMPLE_FLAG_SCREEN_XOR) != 0;
  const uint32_t x = digital ? x0 ^ ox ^ gx : (x0 + ox + gx) % (1u << 24);
  const uint32_t y = digital ? y0 ^ oy ^ gy : (y0 + oy + gy) % (1u << 24);
  out[0] = static_cast<float>(std::ldexp(static_cast<double>(x), -24));
  out[1] = static_cast<float>(std::ldexp(static_cast<double>(y), -24));
}

TEST_F(ScreenTest, InfoAndTableSayWhatIsServed) {
  for (const auto& [spp, tile, method] : {std::tuple<uint32_t, uint32_t, const char*>{1, 8, nullptr},
                                          {4, 16, nullptr},
                                          {16, 8, "fpo-net"},
                                          {8, 4, "fpo-global"}}) {
    const fpo::Sampler s(store_, keys(spp, method));
    const fpo_sampler_info info = s.info();
    const bool digital = method == nullptr || std::strcmp(method, "fpo-net") == 0;
    EXPECT_EQ(info.flags, FPO_SAMPLE_FLAG_SCREEN | (digital ? FPO_SAMPLE_FLAG_SCREEN_XOR : 0u)) << spp;
    EXPECT_EQ(info.screen_tile, tile) << spp;
    EXPECT_EQ(s.screen_tile(), tile);
    EXPECT_EQ(info.sets, spp == 1 ? 1u : spp == 8 ? 2u : 3u);
    const auto t = s.table();
    EXPECT_EQ(fpo_sample_table_check(t.first, t.second), 0);
    EXPECT_EQ(t.first[0], 4.0f);  // older readers refuse it
    EXPECT_EQ(fpo_sample_entry_at(t.first, 0).tile, tile);
  }
  // Without keys nothing changes: no flag, no tile.
  const fpo::Sampler plain(store_, fpo::SamplerOptions(4).method("fpo-net"));
  EXPECT_EQ(plain.info().flags & FPO_SAMPLE_FLAG_SCREEN, 0u);
  EXPECT_EQ(plain.info().screen_tile, 0u);
}

TEST_F(ScreenTest, MissingKeyTileIsNotFoundNamingTheCommand) {
  fpo_sampler_options o = keys(32).get();
  fpo_sampler* s = nullptr;
  EXPECT_EQ(fpo_sampler_create(store_.handle(), &o, &s), FPO_NOT_FOUND);
  EXPECT_EQ(s, nullptr);
  const std::string msg = fpo_store_errmsg(store_.handle());
  EXPECT_NE(msg.find("fpo screen-keys --store STORE --method fpo-net --spp 32"), std::string::npos) << msg;
  // Sets of n = 2 are missing: round-up serves n = 4's keys, FAIL and PREFIX refuse.
  EXPECT_EQ(fpo::Sampler(store_, keys(2)).spp(), 4u);
  o = keys(2).get();
  o.missing_spp = FPO_MISSING_SPP_FAIL;
  EXPECT_EQ(fpo_sampler_create(store_.handle(), &o, &s), FPO_NOT_FOUND);
  o.missing_spp = FPO_MISSING_SPP_PREFIX;
  EXPECT_EQ(fpo_sampler_create(store_.handle(), &o, &s), FPO_NOT_FOUND);
  EXPECT_NE(std::string(fpo_store_errmsg(store_.handle())).find("whole sets"), std::string::npos);
}

TEST_F(ScreenTest, BadOptionsAreRefused) {
  fpo_sampler_options o = keys(4).get();
  fpo_sampler* s = nullptr;
  o.screen = 7;
  EXPECT_EQ(fpo_sampler_create(store_.handle(), &o, &s), FPO_INVALID_ARGUMENT);
  o.screen = FPO_SCREEN_KEYS;
  o.subset_count = 2;
  EXPECT_EQ(fpo_sampler_create(store_.handle(), &o, &s), FPO_INVALID_ARGUMENT);
  EXPECT_NE(std::string(fpo_store_errmsg(store_.handle())).find("screen keys"), std::string::npos);
  fpo_sampler_options d;
  fpo_sampler_options_init(&d, 4);
  EXPECT_EQ(d.screen, FPO_SCREEN_NONE);
}

// For fixed (pixel, index, dimension, frame), over 4096 seeds each sample is
// uniform in the square: chi-square over 8 x 8 cells, KS per coordinate,
// below their 0.01 % tails. (The keys are fixed; only g moves with the seed.)
TEST_F(ScreenTest, EverySampleIsUniformOverSeeds) {
  for (const auto& [spp, method] : {std::pair<uint32_t, const char*>{4, "fpo-net"}, {8, "fpo-global"}}) {
    const fpo::Sampler s(store_, keys(spp, method));
    const float* t = s.table().first;
    for (const auto& [px, py, index, dim] :
         {std::array<uint32_t, 4>{0, 0, 0, 0}, {5, 9, spp - 1, kPixelDim}, {17, 3, 1, 3}}) {
      std::vector<int> cells(64, 0);
      std::vector<double> xs, ys;
      for (uint32_t seed = 0; seed < 4096; ++seed) {
        float xy[2];
        fpo_sample_2d_frame(t, 0, px, py, index, dim, seed, 2, xy);
        ++cells[static_cast<int>(xy[0] * 8) * 8 + static_cast<int>(xy[1] * 8)];
        xs.push_back(xy[0]);
        ys.push_back(xy[1]);
      }
      double chi = 0;
      for (const int c : cells) chi += (c - 64.0) * (c - 64.0) / 64.0;
      EXPECT_LT(chi, 113.7) << spp << " pixel " << px << "," << py;  // 63 dof: P(> 113.7) = 0.01 %
      for (std::vector<double>* z : {&xs, &ys}) {
        std::sort(z->begin(), z->end());
        double d = 0;
        const double count = static_cast<double>(z->size());
        for (size_t i = 0; i < z->size(); ++i) {
          const double at = static_cast<double>(i);
          d = std::max({d, (at + 1.0) / count - (*z)[i], (*z)[i] - at / count});
        }
        EXPECT_LT(d * 64.0, 2.2) << spp;  // KS: P(sqrt(N) D > 2.2) = 0.0125 %
      }
    }
  }
}

// Library, header (C++ and C99), PixelSampler, an exported multi-spp table
// and the formulas written out above: the same bits, for both moves and
// several frames. Built twice, the table is the same (deterministic).
TEST_F(ScreenTest, HeaderLibraryPixelSamplerAndReferenceAgreeBitForBit) {
  fpo_sampler_options to = keys(1).get();
  const std::vector<uint32_t> list = {1, 4, 16};
  size_t words = 0;
  ASSERT_EQ(fpo_store_sample_table(store_.handle(), &to, list.data(), list.size(), nullptr, 0, &words),
            FPO_BUFFER_TOO_SMALL);
  std::vector<float> exported(words);
  ASSERT_EQ(fpo_store_sample_table(store_.handle(), &to, list.data(), list.size(), exported.data(), words, &words),
            FPO_OK)
      << fpo_store_errmsg(store_.handle());
  ASSERT_EQ(fpo_sample_table_check(exported.data(), exported.size()), 0);
  for (const auto& [spp, method] :
       {std::pair<uint32_t, const char*>{1, nullptr}, {4, nullptr}, {16, nullptr}, {8, "fpo-global"}}) {
    const fpo::Sampler sampler(store_, keys(spp, method));
    const fpo::Sampler again(store_, keys(spp, method));
    const auto own = sampler.table(), other = again.table();
    ASSERT_EQ(own.second, other.second);
    ASSERT_EQ(std::memcmp(own.first, other.first, own.second * sizeof(float)), 0);
    const int32_t e = fpo_sample_find(exported.data(), spp);
    fpo::PixelSampler ps(sampler);
    for (uint32_t frame : {0u, 3u}) {
      ps.set_frame(frame);
      for (uint32_t py = 0; py < 20; py += 3)
        for (uint32_t px = 0; px < 20; ++px)
          for (uint32_t i = 0; i < spp; ++i) {
            ps.start_pixel_sample(px, py, i);
            const auto pix = ps.get_pixel_2d();
            for (uint32_t dim : {kPixelDim, 0u, 1u, 2u}) {
              float lib[2], hdr[2], c99[2], ref[2], ext[2];
              ASSERT_EQ(fpo_sampler_sample_2d_frame(sampler.handle(), px, py, i, dim, frame, lib), FPO_OK);
              fpo_sample_2d_frame(own.first, 0, px, py, i, dim, 5, frame, hdr);
              fpo_test_sample_2d_frame_c99(own.first, 0, px, py, i, dim, 5, frame, c99);
              reference_sample(own.first, px, py, i, dim, 5, frame, ref);
              ASSERT_EQ(std::memcmp(lib, hdr, sizeof lib), 0) << spp << " dim " << dim;
              ASSERT_EQ(std::memcmp(lib, c99, sizeof lib), 0) << spp << " dim " << dim;
              ASSERT_EQ(std::memcmp(lib, ref, sizeof lib), 0) << spp << " dim " << dim;
              if (e >= 0) {
                fpo_sample_2d_frame(exported.data(), static_cast<uint32_t>(e), px, py, i, dim, 5, frame, ext);
                ASSERT_EQ(std::memcmp(lib, ext, sizeof lib), 0) << spp << " dim " << dim;
              }
              const auto p = dim == kPixelDim ? pix : ps.get_2d();
              ASSERT_EQ(lib[0], p.first);
              ASSERT_EQ(lib[1], p.second);
              float x = 0;
              ASSERT_EQ(fpo_sampler_sample_1d_frame(sampler.handle(), px, py, i, dim, frame, &x), FPO_OK);
              ASSERT_EQ(x, lib[0]);  // 1D: the x of the 2D sample
              ASSERT_EQ(sampler.sample_1d(px, py, i, dim, frame), x);
            }
          }
    }
  }
}

TEST_F(ScreenTest, TheFrameChangesScreenSamplesOnly) {
  const fpo::Sampler s(store_, keys(4));
  size_t same = 0, total = 0;
  for (uint32_t py = 0; py < 16; ++py)
    for (uint32_t px = 0; px < 16; ++px) {
      EXPECT_EQ(s.sample_2d(px, py, 1, 2), s.sample_2d(px, py, 1, 2, 0));  // no frame = frame 0
      float old[2];
      ASSERT_EQ(fpo_sampler_sample_2d(s.handle(), px, py, 1, 2, old), FPO_OK);
      EXPECT_EQ(old[0], s.sample_2d(px, py, 1, 2).first);
      same += s.sample_2d(px, py, 1, 2, 1) == s.sample_2d(px, py, 1, 2, 0);
      ++total;
    }
  EXPECT_LT(same, total / 16);
  // A keyless sampler does not read the frame (its frames vary by seed).
  const fpo::Sampler plain(store_, fpo::SamplerOptions(4).method("fpo-net"));
  for (uint32_t px = 0; px < 16; ++px) EXPECT_EQ(plain.sample_2d(px, 1, 2, 0, 9), plain.sample_2d(px, 1, 2, 0));
}

// Over base-2 nets the XOR move keeps every pixel's samples of a dimension
// a net (the keys choose only which net and which digital shift).
TEST_F(ScreenTest, XorKeysKeepEveryPixelsPointsANet) {
  for (uint32_t spp : {4u, 16u}) {
    const fpo::Sampler s(store_, keys(spp));
    for (uint32_t py = 0; py < 24; ++py)
      for (uint32_t px = 0; px < 24; ++px) {
        std::vector<float> xy;
        for (uint32_t i = 0; i < spp; ++i) {
          const auto p = s.sample_2d(px, py, i, 3, 1);
          xy.push_back(p.first);
          xy.push_back(p.second);
        }
        ASSERT_TRUE(is_net(xy.data(), spp)) << spp << " pixel " << px << "," << py;
      }
  }
}

// The table check: rule 11 for bad screen entries, rule 2 for a version
// below 4.
TEST_F(ScreenTest, TheTableCheckRefusesBadScreenEntries) {
  const fpo::Sampler s(store_, keys(4));
  const auto t = s.table();
  const std::vector<float> good(t.first, t.first + t.second);
  const fpo_sample_entry ent = fpo_sample_entry_at(good.data(), 0);
  const size_t flags = FPO_SAMPLE_HEADER_WORDS + 5, K = ent.bounds;
  auto broken = [&](size_t word, float value) {
    std::vector<float> b = good;
    b[word] = value;
    return fpo_sample_table_check(b.data(), b.size());
  };
  ASSERT_EQ(broken(0, 4.0f), 0);
  EXPECT_EQ(broken(0, 3.0f), 2);
  for (float tile : {0.0f, 2.0f, 3.0f, 12.0f, 512.0f, 16.5f, NAN}) EXPECT_EQ(broken(K, tile), 11) << tile;
  EXPECT_EQ(broken(K, 8.0f), 0);              // a smaller tile fits (its records are a prefix of the words)
  EXPECT_EQ(broken(K + 1, 3.0f), 11);         // set 3 of 3
  EXPECT_EQ(broken(K + 1, 0.5f), 11);         // not an integer
  EXPECT_EQ(broken(K + 2, 16777216.0f), 11);  // offset >= 2^24
  EXPECT_EQ(broken(K + 3, -1.0f), 11);
  EXPECT_EQ(broken(flags, static_cast<float>(FPO_SAMPLE_FLAG_SCREEN | FPO_SAMPLE_FLAG_STRATA_ALL)), 10);
  EXPECT_EQ(broken(flags, static_cast<float>(FPO_SAMPLE_FLAG_SCREEN | FPO_SAMPLE_FLAG_PREFIX)), 11);
  EXPECT_EQ(broken(flags, static_cast<float>(FPO_SAMPLE_FLAG_SCREEN_XOR)), 11);
  std::vector<float> shorter(good.begin(), good.end() - 1);
  shorter[1] = static_cast<float>(shorter.size());
  EXPECT_EQ(fpo_sample_table_check(shorter.data(), shorter.size()), 11);
}

// Damaged key tiles in a store: FPO_CORRUPT with a message, never a sampler.
TEST(ScreenStore, DamagedKeyTilesAreCorrupt) {
  fpo_test::TempDir dir;
  const std::vector<std::string> damage = {
      "UPDATE screen_keys SET keys = substr(keys, 1, 150)",                    // short BLOB
      "UPDATE screen_keys SET tile = 6",                                       // not a power of two
      "UPDATE screen_keys SET shift = 'sideways'",                             // unknown move
      "UPDATE screen_keys SET set_count = 3",                                  // more sets than listed
      "UPDATE screen_keys SET keys = CAST(X'09' || substr(keys, 2) AS BLOB)",  // key 0 names set 9 of 2
      "DELETE FROM screen_keys_set WHERE position = 0",                        // a gap: position 1 without 0
  };
  for (size_t i = 0; i < damage.size(); ++i) {
    const std::string path = dir.file("d" + std::to_string(i) + ".fpo");
    {
      fpo_rt::StoreBuilder b(path);
      for (int64_t seed = 0; seed < 2; ++seed) b.add_points(fpo_rt::points_for(8, seed), seed, "fpo-global");
      add_random_tile(b, 1, "fpo-global", 8, 4, "toroidal", 2, 7);
      b.exec("DROP TRIGGER screen_keys_set_gone");  // let the damage stay
      b.exec(damage[i]);
    }
    const fpo::Store store = fpo::Store::open(path);
    fpo_sampler_options o;
    fpo_sampler_options_init(&o, 8);
    o.method = "fpo-global";
    o.screen = FPO_SCREEN_KEYS;
    fpo_sampler* s = nullptr;
    EXPECT_EQ(fpo_sampler_create(store.handle(), &o, &s), FPO_CORRUPT) << damage[i];
    EXPECT_EQ(s, nullptr);
    EXPECT_NE(std::string(fpo_store_errmsg(store.handle())).find("screen key tile"), std::string::npos)
        << fpo_store_errmsg(store.handle());
  }
}

// A version 4 store has no key tiles: FPO_NOT_FOUND saying fpo screen-keys
// upgrades it.
TEST(ScreenStore, AVersion4StoreHasNoKeys) {
  fpo_test::TempDir dir;
  const std::string path = dir.file("v4.fpo");
  {
    fpo_rt::StoreBuilder b(path);
    b.add_points(net_points(4, 1), 0, "fpo-net");
    b.exec("DROP TABLE screen_keys_set; DROP TABLE screen_keys; PRAGMA user_version = 4");
  }
  const fpo::Store store = fpo::Store::open(path);
  fpo_sampler_options o = fpo::SamplerOptions(4).screen(FPO_SCREEN_KEYS).get();
  fpo_sampler* s = nullptr;
  EXPECT_EQ(fpo_sampler_create(store.handle(), &o, &s), FPO_NOT_FOUND);
  const std::string msg = fpo_store_errmsg(store.handle());
  EXPECT_NE(msg.find("schema version 4"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fpo screen-keys"), std::string::npos) << msg;
}

// ---- the screen-space property ---------------------------------------------

// sample.h's light behind an occluder edge that moves slowly over the screen
// (the render benchmark's screen-light): f(s) = [s.x + 0.35 s.y < t(p)].
double light_threshold(int x, int y, int w) {
  return 0.55 + 0.4 * std::sin(2 * M_PI * x / (0.9 * w)) * std::cos(2 * M_PI * y / (0.7 * w));
}
double light_reference(double t) { return t >= 0.35 ? t - 0.35 / 2 : t * t / (2 * 0.35); }

// Mean square of the periodic Gaussian blur (sigma 1 px, taps to 3 sigma).
double blurred_mse(const std::vector<double>& e, int w) {
  double g[7], sum = 0;
  for (int d = -3; d <= 3; ++d) sum += g[d + 3] = std::exp(-d * d / 2.0);
  std::vector<double> rows(e.size(), 0.0);
  for (int y = 0; y < w; ++y)
    for (int x = 0; x < w; ++x)
      for (int d = -3; d <= 3; ++d) rows[y * w + x] += g[d + 3] / sum * e[y * w + (x + d + w) % w];
  double total = 0;
  for (int y = 0; y < w; ++y)
    for (int x = 0; x < w; ++x) {
      double v = 0;
      for (int d = -3; d <= 3; ++d) v += g[d + 3] / sum * rows[((y + d + w) % w) * w + x];
      total += v * v;
    }
  return total / static_cast<double>(e.size());
}

double light_blurred_mse(const fpo::Sampler& s, uint32_t spp, int w) {
  std::vector<double> e(static_cast<size_t>(w) * w);
  for (int y = 0; y < w; ++y)
    for (int x = 0; x < w; ++x) {
      const double t = light_threshold(x, y, w);
      double sum = 0;
      for (uint32_t i = 0; i < spp; ++i) {
        const auto p = s.sample_2d(static_cast<uint32_t>(x), static_cast<uint32_t>(y), i, 0);
        sum += p.first + 0.35 * p.second < t ? 1.0 : 0.0;
      }
      e[static_cast<size_t>(y) * w + x] = sum / spp - light_reference(t);
    }
  return blurred_mse(e, w);
}

// Keys optimised by fpo screen-keys (small options, a few seconds) over the
// fixture's fpo-net sets of n = 4: over 6 seeds, the blurred (sigma 1) MSE of
// a 64 x 64 screen-light image is clearly below the keyless sampler's of the
// same sets (the measured ratio is about 0.4 to 0.5).
TEST(ScreenProperty, OptimisedKeysLowerTheBlurredErrorOfACoherentImage) {
  if (std::string(FPO_EXE_PATH).empty()) GTEST_SKIP() << "needs the fpo generator";
  fpo_test::TempDir dir;
  const std::string path = dir.file("p.fpo");
  {
    fpo_rt::StoreBuilder b(path);
    for (int64_t seed = 0; seed < 4; ++seed) b.add_points(net_points(4, 60 + seed), seed, "fpo-net");
  }
  const fpo_test::CliRun run =
      fpo_test::run_fpo("screen-keys --store " + path + " --spp 4 --tile 16 --integrands 256 --sweeps 60 --quiet", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const fpo::Store store = fpo::Store::open(path);
  double with_keys = 0, without = 0;
  for (uint32_t seed = 0; seed < 6; ++seed) {
    with_keys +=
        light_blurred_mse(fpo::Sampler(store, fpo::SamplerOptions(4).screen(FPO_SCREEN_KEYS).seed(seed)), 4, 64);
    without += light_blurred_mse(fpo::Sampler(store, fpo::SamplerOptions(4).method("fpo-net").seed(seed)), 4, 64);
  }
  EXPECT_LT(with_keys, 0.75 * without) << "ratio " << with_keys / without;
}

}  // namespace
