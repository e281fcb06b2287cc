// PCM of disparity events (seeds/004 section 3.2.3) on hand-made events whose
// counts are worked out below, both ground-truth sources, and the CLI's errors.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "tools/pcm.h"

namespace stereovp::eval {
namespace {

namespace aer = kernels::aer;
using aer::Eye;

TEST(Pcm, CountsEventsWithinEachDelta) {
  // GT map 4 x 1: disparities 10, 10, 10 and unknown (0).
  kernels::Image8 map(4, 1, 10);
  map.at(3, 0) = 0;
  const std::vector<aer::DisparityEvent> ev = {
      {0, 0, 0, 10, 1},  // error 0
      {0, 1, 0, 11, 1},  // 1
      {0, 2, 0, 8, 0},   // 2
      {0, 0, 0, 13, 0},  // 3
      {0, 1, 0, 4, 0},   // 6
      {0, 3, 0, 10, 1},  // unknown GT: not scored
  };
  const PcmResult r = pcm(ev, EventGroundTruth::from_map(map, 1.0));
  EXPECT_EQ(r.events, 6);
  EXPECT_EQ(r.with_gt, 5);
  EXPECT_EQ(r.correct[0], 2);
  EXPECT_EQ(r.correct[1], 3);
  EXPECT_EQ(r.correct[2], 4);
  EXPECT_DOUBLE_EQ(r.pcm[0], 40.0);
  EXPECT_DOUBLE_EQ(r.pcm[1], 60.0);
  EXPECT_DOUBLE_EQ(r.pcm[2], 80.0);
  EXPECT_DOUBLE_EQ(r.mean_error, 12.0 / 5.0);
}

TEST(Pcm, MapScaleConvertsRawValues) {
  kernels::Image8 map(1, 1, 40);  // 40 raw units x 0.25 = 10 px
  const PcmResult r = pcm({{0, 0, 0, 11, 1}}, EventGroundTruth::from_map(map, 0.25));
  EXPECT_DOUBLE_EQ(r.pcm[0], 100.0);
  EXPECT_DOUBLE_EQ(r.mean_error, 1.0);
}

TEST(Pcm, EventGroundTruthIsTheLatestLeftEventAtThePixel) {
  aer::Recording rec;
  rec.width = 2;
  rec.height = 1;
  rec.has_ground_truth = true;
  rec.events = {{10, 0, 0, 1, Eye::left, 5},
                {10, 0, 0, 1, Eye::right, aer::kUnknownDisparity},
                {20, 0, 0, 0, Eye::left, 9},
                {30, 0, 0, 0, Eye::left, aer::kUnknownDisparity}};
  const EventGroundTruth gt = EventGroundTruth::from_events(rec);
  EXPECT_LT(gt.at(0, 0, 9), 0) << "before any left event";
  EXPECT_EQ(gt.at(0, 0, 10), 5);
  EXPECT_EQ(gt.at(0, 0, 19), 5);
  EXPECT_EQ(gt.at(0, 0, 20), 9);
  EXPECT_LT(gt.at(0, 0, 30), 0) << "occluded from 30 on";
  EXPECT_LT(gt.at(1, 0, 30), 0) << "no event at the pixel";
  EXPECT_LT(gt.at(5, 0, 30), 0) << "outside";
  const PcmResult r = pcm({{15, 0, 0, 5, 1}, {25, 0, 0, 5, 1}, {35, 0, 0, 5, 1}}, gt);
  EXPECT_EQ(r.with_gt, 2);
  EXPECT_EQ(r.correct[0], 1);  // 5 vs 5; 5 vs 9 is off by 4
  EXPECT_EQ(r.correct[2], 1);
  rec.has_ground_truth = false;
  EXPECT_THROW(EventGroundTruth::from_events(rec), std::invalid_argument);
}

TEST(Pcm, FormatPrintsAllThreeDeltas) {
  PcmResult r;
  r.events = 10;
  r.with_gt = 8;
  r.pcm = {87.5, 100.0, 100.0};
  r.mean_error = 0.25;
  EXPECT_EQ(format_pcm(r),
            "PCM(1)  87.50%  PCM(2) 100.00%  PCM(3) 100.00%  mean error 0.25 px  (8 of 10 events with ground truth)");
}

class PcmCli : public ::testing::Test {
 protected:
  std::string dir = (std::filesystem::temp_directory_path() / ("pcm_test_" + std::to_string(::getpid()))).string();
  void SetUp() override { std::filesystem::create_directories(dir); }
  void TearDown() override { std::filesystem::remove_all(dir); }
};

TEST_F(PcmCli, ScoresADumpAgainstARecording) {
  aer::Recording rec;
  rec.width = 4;
  rec.height = 1;
  rec.has_ground_truth = true;
  rec.events = {{1, 2, 0, 1, Eye::left, 2}};
  aer::write_recording(dir + "/rec.svpevt", rec);
  std::vector<std::uint64_t> words = aer::disparity_stream({{5, 2, 0, 2, 1}, {6, 2, 0, 0, 1}});
  words.push_back(0xDEADBEEF);  // what follows END in a buffer is ignored
  aer::write_file(dir + "/out.bin", aer::to_bytes(words));
  testing::internal::CaptureStdout();
  EXPECT_EQ(run_pcm_cli({"--events", dir + "/out.bin", "--gt-events", dir + "/rec.svpevt"}), 0);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("PCM(1)  50.00%  PCM(2) 100.00%"), std::string::npos) << out;
}

TEST_F(PcmCli, BadArgumentsExitTwo) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(run_pcm_cli({"--events", dir + "/none.bin", "--gt-events", dir + "/none.svpevt"}), 2);
  EXPECT_EQ(run_pcm_cli({"--events", dir + "/none.bin"}), 2);
  EXPECT_EQ(run_pcm_cli({"--events", "a", "--gt", "b", "--gt-scale", "-1"}), 2);
  EXPECT_EQ(run_pcm_cli({"--events", "a", "--bogus", "b"}), 2);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("none.bin"), std::string::npos) << err;
  EXPECT_NE(err.find("--gt-scale: '-1' is not a positive number"), std::string::npos) << err;
  EXPECT_NE(err.find("unknown option '--bogus'"), std::string::npos) << err;
}

}  // namespace
}  // namespace stereovp::eval
