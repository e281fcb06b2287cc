#include "models/kernels/pipeline.h"

#include <gtest/gtest.h>

#include "tests/models/kernels/kernel_test_util.h"

namespace stereovp::kernels {
namespace {

// Runs the five blocks as line streams chained one line at a time, the way
// the TLM models do; must equal the frame pipeline bit for bit.
Image8 streamed_pipeline(const Image8& left, const Image8& right, const PipelineParams& p) {
  const int w = left.width;
  MeanFilterStream mean_l(p.mean(), w), mean_r(p.mean(), w);
  CensusStream census_l(p.census(), w), census_r(p.census(), w);
  CorrelationStream corr(p.correlation(), w);
  ValidationStream valid(p.validation(), w);
  MedianFilterStream median(p.median(), w);
  Image8 out(w, left.height);
  int y_out = 0;
  auto to_median = [&](const std::uint8_t* line) {
    if (const std::uint8_t* m = median.push(line)) std::copy(m, m + w, out.row(y_out++));
  };
  auto to_corr = [&](const std::uint64_t* cl, const std::uint64_t* cr) {
    const auto d = corr.push(cl, cr);
    to_median(valid.push(d.left_to_right, d.right_to_left));
  };
  // Both sides run in lock step, so a census line of each side is ready together.
  auto to_census = [&](const std::uint8_t* ml, const std::uint8_t* mr) {
    const std::uint64_t* cl = census_l.push(ml);
    const std::uint64_t* cr = census_r.push(mr);
    if (cl) to_corr(cl, cr);
  };
  for (int y = 0; y < left.height; ++y) {
    const std::uint8_t* ml = mean_l.push(left.row(y));
    const std::uint8_t* mr = mean_r.push(right.row(y));
    if (ml) to_census(ml, mr);
  }
  for (const std::uint8_t* ml; (ml = mean_l.flush()) != nullptr;) to_census(ml, mean_r.flush());
  mean_r.flush();  // re-arm
  for (const std::uint64_t* cl; (cl = census_l.flush()) != nullptr;) to_corr(cl, census_r.flush());
  census_r.flush();
  for (const std::uint8_t* m; (m = median.flush()) != nullptr;) {
    std::copy(m, m + w, out.row(y_out++));
  }
  EXPECT_EQ(y_out, left.height);
  return out;
}

TEST(Pipeline, DefaultsAreTheCensusPipeline) {
  const PipelineParams p;
  EXPECT_EQ(p.mean_size, 3);
  EXPECT_EQ(p.census_size, 7);
  EXPECT_EQ(p.max_disparity, 64);
  EXPECT_EQ(p.median_size, 3);
  EXPECT_EQ(p.invalid(), 65);
}

TEST(Pipeline, StagesEqualTheBlocksComposed) {
  const Image8 l = test::random_image(37, 23, 1);
  const Image8 r = test::random_image(37, 23, 2);
  PipelineParams p;
  p.max_disparity = 16;
  const PipelineStages s = census_pipeline_stages(l, r, p);
  EXPECT_EQ(s.mean_left, mean_filter(l, p.mean()));
  EXPECT_EQ(s.census_right, census_transform(mean_filter(r, p.mean()), p.census()));
  EXPECT_EQ(s.validated, validate_lr(s.raw.left_to_right, s.raw.right_to_left, p.validation()));
  EXPECT_EQ(s.disparity, median_filter(s.validated, p.median()));
  EXPECT_EQ(census_pipeline(l, r, p), s.disparity);
}

TEST(Pipeline, BufferOwnerGivesTheSameResultFrameAfterFrame) {
  const Image8 l1 = test::random_image(37, 23, 3), r1 = test::random_image(37, 23, 4);
  const Image8 l2 = test::random_image(37, 23, 5), r2 = test::random_image(37, 23, 6);
  const Image8 l3 = test::random_image(20, 9, 7), r3 = test::random_image(20, 9, 8);
  const PipelineParams p;
  CensusPipeline pipe(p);
  // Reused buffers hold the previous frame's pixels: results must not depend on them.
  EXPECT_EQ(pipe.run(l1, r1), census_pipeline(l1, r1, p));
  EXPECT_EQ(pipe.run(l2, r2), census_pipeline(l2, r2, p));
  EXPECT_EQ(pipe.run(l3, r3), census_pipeline(l3, r3, p));
  EXPECT_EQ(pipe.run(l1, r1), census_pipeline(l1, r1, p));
  EXPECT_EQ(pipe.stages().mean_left, mean_filter(l1, p.mean()));
}

TEST(Pipeline, StreamedEqualsFrameOnAloe) {
  const cv::Mat lm = test::load_aloe("aloeL.jpg"), rm = test::load_aloe("aloeR.jpg");
  if (lm.empty() || rm.empty()) GTEST_SKIP() << "opencv-doc Aloe images not installed";
  const cv::Rect roi(500, 400, 137, 61);
  const Image8 l = test::from_mat(lm(roi)), r = test::from_mat(rm(roi));
  const PipelineParams p;
  EXPECT_EQ(streamed_pipeline(l, r, p), census_pipeline(l, r, p));
  PipelineParams q;
  q.mean_size = 5;
  q.census_size = 5;
  q.median_size = 5;
  q.max_disparity = 20;
  q.lr_delta = 1;
  EXPECT_EQ(streamed_pipeline(l, r, q), census_pipeline(l, r, q));
}

TEST(Pipeline, StreamedEqualsFrameOnOddSizes) {
  for (auto [w, h] : test::stream_sizes()) {
    const Image8 l = test::random_image(w, h, 5u + w);
    const Image8 r = test::random_image(w, h, 6u + h);
    EXPECT_EQ(streamed_pipeline(l, r, PipelineParams{}), census_pipeline(l, r, PipelineParams{}))
        << w << "x" << h;
  }
}

TEST(Pipeline, RecoversAConstantShift) {
  const int shift = 9;
  const Image8 wide = test::random_image(120 + shift, 40, 77);
  Image8 left(120, 40), right(120, 40);
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 120; ++x) {
      left.at(x, y) = wide.at(x, y);  // a point at left x is at right x - shift
      right.at(x, y) = wide.at(x + shift, y);
    }
  }
  PipelineParams p;
  p.max_disparity = 16;
  const Image8 d = census_pipeline(left, right, p);
  for (int y = 0; y < 40; ++y) {
    for (int x = shift + 4; x < 116; ++x) ASSERT_EQ(d.at(x, y), shift) << x << "," << y;
  }
}

}  // namespace
}  // namespace stereovp::kernels
