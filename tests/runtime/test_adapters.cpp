// SPDX-License-Identifier: MIT
// Adapter sketches: the FPO sampler behind pbrt-v4's Sampler interface and
// behind Mitsuba 3's, compiled against minimal stand-ins of those interfaces
// (written here from their documented method lists; the real renderers are
// too heavy to build in the tests). Each stand-in renderer drives its sampler
// the way that renderer does; the adapters must give fpo::PixelSampler's
// samples and unbiased estimates. docs/sampler.md shows the same adapters.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>

#include "fpo/fpo.h"
#include "fpo/fpo.hpp"
#include "fpo/sample.h"
#include "support/runtime_store_builder.h"
#include "support/sample_table_builder.h"
#include "support/test_helpers.h"

namespace {

// ---- pbrt-v4 stand-in: the methods pbrt's integrators call on a Sampler.
namespace pbrt_standin {
using Float = float;
struct Point2i {
  int x, y;
};
struct Point2f {
  Float x, y;
};
struct CameraSample {
  Point2f pFilm;
  Point2f pLens;
  Float time;
};
// What pbrt's GetCameraSample() does with any sampler type.
template <class SamplerT>
CameraSample get_camera_sample(SamplerT& sampler, Point2i pPixel) {
  CameraSample cs;
  const Point2f u = sampler.GetPixel2D();
  cs.pFilm = {static_cast<Float>(pPixel.x) + 0.5f + (u.x - 0.5f), static_cast<Float>(pPixel.y) + 0.5f + (u.y - 0.5f)};
  cs.time = sampler.Get1D();
  cs.pLens = sampler.Get2D();
  return cs;
}
}  // namespace pbrt_standin

// The adapter: pbrt's Sampler interface over fpo::PixelSampler.
class FpoPbrtSampler {
 public:
  explicit FpoPbrtSampler(const fpo::Sampler& s) : ps_(s) {}
  int SamplesPerPixel() const { return static_cast<int>(ps_.samples_per_pixel()); }
  void StartPixelSample(pbrt_standin::Point2i p, int sampleIndex, int dimension = 0) {
    ps_.start_pixel_sample(static_cast<uint32_t>(p.x), static_cast<uint32_t>(p.y), static_cast<uint32_t>(sampleIndex),
                           static_cast<uint32_t>(dimension));
  }
  pbrt_standin::Float Get1D() { return ps_.get_1d(); }
  pbrt_standin::Point2f Get2D() {
    const auto xy = ps_.get_2d();
    return {xy.first, xy.second};
  }
  pbrt_standin::Point2f GetPixel2D() {
    const auto xy = ps_.get_pixel_2d();
    return {xy.first, xy.second};
  }
  FpoPbrtSampler Clone() const { return *this; }  // per thread: a copy

 private:
  fpo::PixelSampler ps_;
};

// ---- Mitsuba 3 stand-in: the scalar-variant Sampler interface.
namespace mitsuba_standin {
struct Point2f {
  float x, y;
};
class Sampler {
 public:
  explicit Sampler(uint32_t sample_count) : m_sample_count(sample_count) {}
  virtual ~Sampler() = default;
  // Mitsuba seeds a sampler per pixel (block, wavefront); scalar: size 1.
  virtual void seed(uint32_t seed, uint32_t wavefront_size = 1) {
    (void)wavefront_size;
    m_base_seed = seed;
    m_sample_index = 0;
    m_dimension_index = 0;
  }
  virtual float next_1d() = 0;
  virtual Point2f next_2d() = 0;
  // After each sample: the next index, dimensions from 0 again.
  virtual void advance() {
    ++m_sample_index;
    m_dimension_index = 0;
  }
  uint32_t sample_count() const { return m_sample_count; }

 protected:
  uint32_t m_sample_count;
  uint32_t m_base_seed = 0;
  uint32_t m_sample_index = 0;
  uint32_t m_dimension_index = 0;
};
}  // namespace mitsuba_standin

// The adapter: Mitsuba's seed() names the pixel (its seed value differs per
// pixel), the sample index and dimension counters are Mitsuba's own. It uses
// fpo/sample.h directly, as a vectorized (Dr.Jit) port would, lane by lane.
class FpoMitsubaSampler final : public mitsuba_standin::Sampler {
 public:
  FpoMitsubaSampler(const fpo::Sampler& s, uint32_t sampler_seed)
      : Sampler(s.spp()),
        table_(s.table().first),
        entry_(fpo_sample_entry_at(table_, 0)),
        seed_key_(fpo_sample_seed_key(sampler_seed)) {}
  void seed(uint32_t seed, uint32_t wavefront_size = 1) override {
    Sampler::seed(seed, wavefront_size);
    pixel_key_ = fpo_sample_pixel_key_seeded(seed_key_, seed, 0);
  }
  float next_1d() override {
    return fpo_sample_1d_keyed(entry_, fpo_sample_dim_key(pixel_key_, m_dimension_index++),
                               m_sample_index % m_sample_count);
  }
  mitsuba_standin::Point2f next_2d() override {
    float xy[2];
    fpo_sample_2d_keyed(table_, entry_, fpo_sample_dim_key(pixel_key_, m_dimension_index++),
                        m_sample_index % m_sample_count, xy);
    return {xy[0], xy[1]};
  }

 private:
  const float* table_;
  fpo_sample_entry entry_;
  uint32_t seed_key_, pixel_key_ = 0;
};

class AdapterTest : public testing::Test {
 protected:
  void SetUp() override {
    {
      fpo_rt::StoreBuilder b(dir_.file("a.fpo"));
      for (int64_t seed = 0; seed < 4; ++seed) b.add_set(fpo_rt::SetRow{"fpo-global", 16, seed});
    }
    store_ = fpo::Store::open(dir_.file("a.fpo"));
  }
  fpo_test::TempDir dir_;
  fpo::Store store_;
};

TEST_F(AdapterTest, PbrtFlowGivesThePixelSamplersSamplesUnbiased) {
  const fpo::Sampler sampler(store_, fpo::SamplerOptions(16).seed(2).strata(FPO_STRATA_NONE));
  FpoPbrtSampler pbrt_sampler(sampler);
  FpoPbrtSampler clone = pbrt_sampler.Clone();
  fpo::PixelSampler reference(sampler);
  fpo_test::Stats film, lens_time;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      double a = 0, b = 0;
      for (int i = 0; i < pbrt_sampler.SamplesPerPixel(); ++i) {
        pbrt_sampler.StartPixelSample({x, y}, i);
        const pbrt_standin::CameraSample cs = pbrt_standin::get_camera_sample(pbrt_sampler, {x, y});
        reference.start_pixel_sample(static_cast<uint32_t>(x), static_cast<uint32_t>(y), static_cast<uint32_t>(i));
        const auto film_ref = reference.get_pixel_2d();
        EXPECT_EQ(cs.pFilm.x, static_cast<float>(x) + 0.5f + (film_ref.first - 0.5f));
        EXPECT_EQ(cs.time, reference.get_1d());
        EXPECT_EQ(cs.pLens.y, reference.get_2d().second);
        clone.StartPixelSample({x, y}, i);
        EXPECT_EQ(clone.GetPixel2D().x, film_ref.first);
        a += cs.pFilm.x - static_cast<float>(x);  // 1/2
        b += cs.pLens.x * cs.time;                // 1/4: independent dimensions
      }
      film.add(a / 16);
      lens_time.add(b / 16);
    }
  EXPECT_LT(std::fabs(film.mean() - 0.5), 3 * film.standard_error());
  EXPECT_LT(std::fabs(lens_time.mean() - 0.25), 3 * lens_time.standard_error());
}

TEST_F(AdapterTest, MitsubaFlowCountsDimensionsAndSamples) {
  const fpo::Sampler sampler(store_, fpo::SamplerOptions(16).strata(FPO_STRATA_NONE));
  std::unique_ptr<mitsuba_standin::Sampler> s = std::make_unique<FpoMitsubaSampler>(sampler, 9);
  fpo_test::Stats product;
  const float* table = sampler.table().first;
  for (uint32_t pixel = 0; pixel < 2000; ++pixel) {
    s->seed(pixel * 7919u);
    double acc = 0;
    for (uint32_t i = 0; i < s->sample_count(); ++i) {
      const auto p = s->next_2d();
      const float u = s->next_1d();
      const auto q = s->next_2d();
      // The header with Mitsuba's (seed, sample, dimension) gives the same.
      float expected[2];
      fpo_sample_2d(table, 0, pixel * 7919u, 0, i, 2, 9, expected);
      EXPECT_EQ(q.x, expected[0]);
      EXPECT_EQ(q.y, expected[1]);
      acc += (p.x - 0.5) * (u - 0.5) + (p.y - 0.5) * (q.x - 0.5);
      s->advance();
    }
    product.add(acc / s->sample_count());
  }
  EXPECT_LT(std::fabs(product.mean()), 3 * product.standard_error());
}

}  // namespace
