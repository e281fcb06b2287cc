#include "platform/units.h"

#include <gtest/gtest.h>

namespace stereovp {
namespace {

TEST(ParseDuration, Units) {
    EXPECT_EQ(parse_duration("10ms")->value(), 10'000'000'000ull);
    EXPECT_EQ(parse_duration("2.5s")->value(), 2'500'000'000'000ull);
    EXPECT_EQ(parse_duration("1us")->value(), 1'000'000ull);
    EXPECT_EQ(parse_duration("7ns")->value(), 7'000ull);
    EXPECT_FALSE(parse_duration("10"));
    EXPECT_FALSE(parse_duration("10 parsecs"));
    EXPECT_FALSE(parse_duration("-1s"));
    EXPECT_FALSE(parse_duration("ms"));
}

TEST(ParseDuration, RangeIsOnePicosecondToAMillionSeconds) {
    EXPECT_EQ(parse_duration("1ps")->value(), 1ull);
    EXPECT_EQ(parse_duration("0.6ps")->value(), 1ull) << "rounds to the nearest picosecond";
    EXPECT_FALSE(parse_duration("0.4ps")) << "would round to 0, which is rejected like 0";
    EXPECT_FALSE(parse_duration("1e-13s"));
    EXPECT_EQ(parse_duration("1e6s")->value(), 1'000'000'000'000'000'000ull);
    // 1e7 s is 1e19 ps, past 2^63: it must be refused, not wrap.
    EXPECT_FALSE(parse_duration("1e7s"));
    EXPECT_FALSE(parse_duration("1e300s"));
    EXPECT_FALSE(parse_duration("infs"));
    EXPECT_FALSE(parse_duration("nan"));
}

}  // namespace
}  // namespace stereovp
