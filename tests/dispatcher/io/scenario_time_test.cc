#include "dispatcher/io/scenario_time.h"

#include <gtest/gtest.h>

namespace fleetplan::dispatcher {
namespace {

TEST(ClockTime, ParsesHoursMinutesAndSeconds) {
  EXPECT_DOUBLE_EQ(*parse_clock_time("09:01"), 9 * 60 + 1);
  EXPECT_DOUBLE_EQ(*parse_clock_time("9:01"), 9 * 60 + 1);
  EXPECT_DOUBLE_EQ(*parse_clock_time("00:00:30"), 0.5);
  EXPECT_DOUBLE_EQ(*parse_clock_time("25:00"), 25 * 60);  // past midnight
}

TEST(ClockTime, RejectsMalformedText) {
  EXPECT_FALSE(parse_clock_time("0901"));
  EXPECT_FALSE(parse_clock_time("09:1"));
  EXPECT_FALSE(parse_clock_time("09:60"));
  EXPECT_FALSE(parse_clock_time("9:01:5"));
  EXPECT_FALSE(parse_clock_time("ab:cd"));
  EXPECT_FALSE(parse_clock_time("09:01:00:00"));
  EXPECT_FALSE(parse_clock_time(":01"));
}

TEST(ReadTime, NumbersAreMinutesAndClockTimesAreRelativeToStart) {
  const YamlField root = parse_yaml("a: 2.5\nb: '09:03'\nc: 09:03\n", "t.yaml");
  EXPECT_DOUBLE_EQ(read_time(root.require("a"), 9 * 60), 2.5);
  EXPECT_DOUBLE_EQ(read_time(root.require("b"), 9 * 60), 3);
  EXPECT_DOUBLE_EQ(read_time(root.require("c"), 9 * 60), 3);  // unquoted works too
  EXPECT_DOUBLE_EQ(read_time(root.require("c"), 0), 9 * 60 + 3);
}

}  // namespace
}  // namespace fleetplan::dispatcher
