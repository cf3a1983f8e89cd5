// SPDX-License-Identifier: MIT
// EXR files through OpenEXR: values survive a round trip; failures name the file.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "measures/exr_image.h"
#include "measures/spectrum.h"
#include "methods/baselines/baselines.h"
#include "support/test_helpers.h"
#include "torus/random_points.h"

namespace {

using namespace fpo::gen::analysis;

ExrChannel hashed_channel(const std::string& name, std::size_t size, std::uint64_t seed) {
  ExrChannel c{name, std::vector<float>(size)};
  for (std::size_t i = 0; i < size; ++i)
    c.values[i] =
        static_cast<float>(std::ldexp(fpo::gen::hashed_unit(seed, i, 0) - 0.5, static_cast<int>(i % 60) - 30));
  return c;
}

TEST(Exr, ChannelsRoundTripExactly) {
  fpo_test::TempDir dir;
  ExrImage image;
  image.width = 37;
  image.height = 11;  // not square: rows and columns must not swap
  // Given out of order: OpenEXR stores channels sorted by name.
  image.channels = {hashed_channel("gaussian.Y", 37 * 11, 1), hashed_channel("box.Y", 37 * 11, 2),
                    hashed_channel("Y", 37 * 11, 3)};
  image.channels[0].values[5] = std::numeric_limits<float>::infinity();
  image.channels[1].values[7] = std::numeric_limits<float>::denorm_min();
  const std::string path = dir.file("round.exr");
  write_exr(path, image);
  const ExrImage back = read_exr(path);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 11);
  ASSERT_EQ(back.channels.size(), 3u);
  EXPECT_EQ(back.channels[0].name, "Y");
  EXPECT_EQ(back.channels[1].name, "box.Y");
  EXPECT_EQ(back.channels[2].name, "gaussian.Y");
  for (const ExrChannel& c : image.channels) EXPECT_EQ(back.channel(c.name).values, c.values) << c.name;
}

TEST(Exr, PeriodogramReadsBackWithTheSameValues) {
  fpo_test::TempDir dir;
  const Periodogram p =
      periodogram({fpo::gen::uniform_random_points(128, 4), fpo::gen::uniform_random_points(128, 5)}, 32);
  const std::string path = dir.file("spectrum.exr");
  write_exr(path, periodogram_image(p));
  const ExrImage back = read_exr(path);
  ASSERT_EQ(back.width, 32);
  ASSERT_EQ(back.height, 32);
  const std::vector<float>& y = back.channel("Y").values;
  for (int ky = -16; ky < 16; ++ky)
    for (int kx = -16; kx < 16; ++kx)
      EXPECT_EQ(y[static_cast<std::size_t>((ky + 16) * 32 + kx + 16)], static_cast<float>(p.at(kx, ky)));
  EXPECT_EQ(y[16 * 32 + 16], 128.0f);  // DC at the centre
}

TEST(Exr, FailuresNameTheFile) {
  fpo_test::TempDir dir;
  ExrImage image{2, 2, {{"Y", {0, 1, 2, 3}}}};
  const std::string unwritable = dir.file("missing-dir/x.exr");
  try {
    write_exr(unwritable, image);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(unwritable), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_exr(dir.file("nothing.exr")), std::runtime_error);
  fpo_test::write_file(dir.file("text.exr"), "not an EXR file");
  EXPECT_THROW(read_exr(dir.file("text.exr")), std::runtime_error);
}

TEST(Exr, RejectsMalformedImages) {
  fpo_test::TempDir dir;
  EXPECT_THROW(write_exr(dir.file("a.exr"), ExrImage{2, 2, {{"Y", {0, 1, 2}}}}), std::invalid_argument);
  EXPECT_THROW(write_exr(dir.file("b.exr"), ExrImage{2, 2, {{"Y", {0, 1, 2, 3}}, {"Y", {0, 1, 2, 3}}}}),
               std::invalid_argument);
  EXPECT_THROW(write_exr(dir.file("c.exr"), ExrImage{0, 2, {}}), std::invalid_argument);
  EXPECT_THROW(ExrImage{}.channel("Y"), std::out_of_range);
}

}  // namespace
