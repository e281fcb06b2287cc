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

}  // namespace
}  // namespace stereovp
