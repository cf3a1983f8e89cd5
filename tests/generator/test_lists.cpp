// SPDX-License-Identifier: MIT
// Integer lists as the CLI reads them: every documented form, and clear
// rejection of everything else.
#include <gtest/gtest.h>

#include "util/int_list.h"

using fpo::gen::parse_int_list;
using V = std::vector<std::uint64_t>;

TEST(IntList, SingleValuesAndCommaLists) {
  EXPECT_EQ(parse_int_list("256"), V{256});
  EXPECT_EQ(parse_int_list("16,64,256"), (V{16, 64, 256}));
}

TEST(IntList, InclusiveRanges) {
  EXPECT_EQ(parse_int_list("0-3"), (V{0, 1, 2, 3}));
  EXPECT_EQ(parse_int_list("5..7"), (V{5, 6, 7}));
  EXPECT_EQ(parse_int_list("100..200:50"), (V{100, 150, 200}));
  EXPECT_EQ(parse_int_list("100..210:50"), (V{100, 150, 200}));
  EXPECT_EQ(parse_int_list("7-7"), V{7});
}

TEST(IntList, PowersOfTwoWithinBounds) {
  EXPECT_EQ(parse_int_list("16..4096:pow2"), (V{16, 32, 64, 128, 256, 512, 1024, 2048, 4096}));
  EXPECT_EQ(parse_int_list("3..20:pow2"), (V{4, 8, 16}));
  EXPECT_EQ(parse_int_list("1..1:pow2"), V{1});
}

TEST(IntList, MixedItemsKeepFirstAppearanceWithoutRepeats) {
  EXPECT_EQ(parse_int_list("8,1-3,2,16..32:pow2,8"), (V{8, 1, 2, 3, 16, 32}));
}

TEST(IntList, MalformedTextIsRejected) {
  for (const char* bad : {"", ",", "1,", ",1", "a", "1.5", "-3", "5-2", "1..", "..4", "1..4:0", "1..4:x",
                          "100..102:", "16..64:,8", "1-2-3", "99999999999999999999999", "1..10000000", " 1"})
    EXPECT_THROW(parse_int_list(bad), std::invalid_argument) << "'" << bad << "'";
}

TEST(IntList, NumbersParseStrictly) {
  EXPECT_EQ(fpo::gen::parse_uint("42"), 42u);
  EXPECT_THROW(fpo::gen::parse_uint("42x"), std::invalid_argument);
  EXPECT_DOUBLE_EQ(fpo::gen::parse_double("0.925"), 0.925);
  EXPECT_DOUBLE_EQ(fpo::gen::parse_double("1e-9"), 1e-9);
  EXPECT_THROW(fpo::gen::parse_double("nan"), std::invalid_argument);
  EXPECT_THROW(fpo::gen::parse_double("inf"), std::invalid_argument);
  EXPECT_THROW(fpo::gen::parse_double("0.9x"), std::invalid_argument);
}
