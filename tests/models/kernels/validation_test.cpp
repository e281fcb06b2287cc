#include "models/kernels/validation.h"

#include <algorithm>
#include <cstdlib>

#include <gtest/gtest.h>

#include "tests/models/kernels/kernel_test_util.h"

namespace stereovp::kernels {
namespace {

// Reference in the issue's own words, per pixel with explicit range checks.
Image8 reference_validate(const Image8& lr, const Image8& rl, int dmax, int delta) {
  Image8 out(lr.width, lr.height);
  for (int y = 0; y < lr.height; ++y) {
    for (int x = 0; x < lr.width; ++x) {
      const int d = lr.at(x, y);
      bool keep = false;
      if (d <= dmax && x - d >= 0 && x - d < lr.width) {
        const int e = rl.at(x - d, y);
        keep = e <= dmax && std::abs(d - e) < delta;
      }
      out.at(x, y) = static_cast<std::uint8_t>(keep ? d : dmax + 1);
    }
  }
  return out;
}

TEST(Validation, HandMadeRow) {
  // D = 4, delta = 1 (exact agreement). Invalid = 5.
  Image8 lr(6, 1), rl(6, 1);
  const std::uint8_t l[6] = {0, 1, 2, 4, 5, 2};  // x=3: 3-4 < 0; x=4: 5 > D
  const std::uint8_t r[6] = {0, 1, 2, 1, 5, 0};  // rl[3]=1 vs lr[5]=2 mismatch
  std::copy(l, l + 6, lr.pixels.begin());
  std::copy(r, r + 6, rl.pixels.begin());
  const Image8 out = validate_lr(lr, rl, ValidationParams{4, 1});
  const std::uint8_t expected[6] = {0, 5, 5, 5, 5, 5};
  // x=1: rl[0]=0 != 1; x=2: rl[0]=0 != 2; x=5: rl[3]=1 != 2.
  EXPECT_EQ(std::vector<std::uint8_t>(out.pixels.begin(), out.pixels.end()),
            std::vector<std::uint8_t>(expected, expected + 6));
  // delta = 2 tolerates the off-by-one pairs x=1 (1 vs 0) and x=5 (2 vs 1).
  const Image8 loose = validate_lr(lr, rl, ValidationParams{4, 2});
  EXPECT_EQ(loose.at(1, 0), 1);
  EXPECT_EQ(loose.at(2, 0), 5);
  EXPECT_EQ(loose.at(5, 0), 2);
}

TEST(Validation, MatchesReferenceOnRandomMaps) {
  for (int delta : {1, 2, 3}) {
    for (int dmax : {4, 64}) {
      // Values up to dmax+2 so inputs that are already invalid appear too.
      const Image8 lr = test::random_image(37, 23, 40 + delta, 0, dmax + 2);
      const Image8 rl = test::random_image(37, 23, 50 + delta, 0, dmax + 2);
      EXPECT_EQ(validate_lr(lr, rl, ValidationParams{dmax, delta}),
                reference_validate(lr, rl, dmax, delta))
          << "D=" << dmax << " delta=" << delta;
    }
  }
}

TEST(Validation, StreamEqualsFrame) {
  const Image8 lr = test::random_image(37, 23, 1, 0, 3);
  const Image8 rl = test::random_image(37, 23, 2, 0, 3);
  const ValidationParams p{3, 2};
  const Image8 frame = validate_lr(lr, rl, p);
  ValidationStream stream(p, 37);
  for (int y = 0; y < 23; ++y) {
    const std::uint8_t* line = stream.push(lr.row(y), rl.row(y));
    EXPECT_TRUE(std::equal(line, line + 37, frame.row(y))) << "row " << y;
  }
}

// Run-time range d = 9 below the synthesised 64: inputs above 9 and failed checks read 10.
TEST(Validation, StreamAtARuntimeRangeBelowTheSynthesisedOneMatchesTheReference) {
  const Image8 lr = test::random_image(41, 13, 61, 0, 12);
  const Image8 rl = test::random_image(41, 13, 62, 0, 12);
  const Image8 want = reference_validate(lr, rl, 9, 2);
  ValidationStream stream(ValidationParams{9, 2}, 41);
  int invalid = 0;
  for (int y = 0; y < 13; ++y) {
    const std::uint8_t* line = stream.push(lr.row(y), rl.row(y));
    EXPECT_TRUE(std::equal(line, line + 41, want.row(y))) << "row " << y;
    invalid += static_cast<int>(std::count(line, line + 41, 10));
  }
  EXPECT_GT(invalid, 0) << "the invalid value is d + 1 = 10";
}

TEST(Validation, RejectsBadParameters) {
  EXPECT_THROW((ValidationParams{64, 0}.validate()), std::invalid_argument);
  EXPECT_THROW((ValidationParams{255, 1}.validate()), std::invalid_argument);
  EXPECT_THROW(validate_lr(Image8(3, 3), Image8(3, 4), ValidationParams{}), std::invalid_argument);
}

}  // namespace
}  // namespace stereovp::kernels
