// AER words and event files: the bit layout of docs/EVENTS.md written out by
// hand, round trips, and the errors a bad file gets.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "models/kernels/aer.h"

namespace stereovp::kernels::aer {
namespace {

TEST(AerWords, LayoutIsTheDocumentedOne) {
  const Event e{100, 5, 7, 1, Eye::right, kUnknownDisparity};
  EXPECT_EQ(event_word(e), 100u | (5ull << 32) | (7ull << 43) | (1ull << 62));
  const DisparityEvent d{0x12345678, 2047, 1, 200, 0};
  EXPECT_EQ(disparity_word(d), 0x12345678ull | (2047ull << 32) | (1ull << 43) | (200ull << 54));
  EXPECT_EQ(end_word(9), (1ull << 63) | 9u);
  EXPECT_EQ(tick_word(9), (1ull << 63) | (1ull << 54) | 9u);
  EXPECT_EQ(word_kind(event_word(e)), WordKind::event);
  EXPECT_EQ(word_kind(end_word(0)), WordKind::end);
  EXPECT_EQ(word_kind(tick_word(0)), WordKind::tick);
}

TEST(AerWords, RoundTrip) {
  const Event e{4000000000u, 2047, 2047, 0, Eye::left, kUnknownDisparity};
  EXPECT_EQ(word_event(event_word(e), Eye::left), e);
  const DisparityEvent d{77, 3, 4, 15, 1};
  EXPECT_EQ(word_disparity(disparity_word(d)), d);
  // Time wraps at 2^32 us in a word (the file keeps all 64 bits).
  EXPECT_EQ(word_time(event_word({(1ull << 32) + 5, 0, 0, 0, Eye::left, 0})), 5u);
}

TEST(AerWords, DisparityStreamEndsWithEnd) {
  const std::vector<DisparityEvent> ev = {{1, 2, 3, 4, 1}, {9, 8, 7, 6, 0}};
  const std::vector<std::uint64_t> words = disparity_stream(ev);
  ASSERT_EQ(words.size(), 3u);
  EXPECT_EQ(words.back(), end_word(9));
  EXPECT_EQ(read_disparity_stream(words, "buf"), ev);
  const std::vector<std::uint8_t> bytes = to_bytes(words);
  ASSERT_EQ(bytes.size(), 24u);
  EXPECT_EQ(bytes[0], 1u) << "little-endian";
  EXPECT_EQ(from_bytes(bytes.data(), bytes.size()), words);
  EXPECT_THROW(from_bytes(bytes.data(), 7), std::invalid_argument);
}

TEST(AerWords, StreamWithoutEndOrWithTicksIsRejected) {
  try {
    read_disparity_stream({disparity_word({1, 2, 3, 4, 1})}, "dump.bin");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dump.bin: no END word"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_disparity_stream({tick_word(1), end_word(1)}, "x"), std::invalid_argument);
}

TEST(AerWords, SortIsByTimeLeftFirstAndStable) {
  std::vector<Event> ev = {{5, 1, 0, 0, Eye::right, 0}, {5, 2, 0, 0, Eye::left, 0}, {3, 3, 0, 0, Eye::right, 0},
                           {5, 4, 0, 0, Eye::left, 0}};
  sort_events(ev);
  EXPECT_EQ(ev[0].x, 3);
  EXPECT_EQ(ev[1].x, 2);
  EXPECT_EQ(ev[2].x, 4);
  EXPECT_EQ(ev[3].x, 1);
}

class EventFile : public ::testing::Test {
 protected:
  std::string path = (std::filesystem::temp_directory_path() /
                      ("aer_test_" + std::to_string(::getpid()) + ".svpevt")).string();
  void TearDown() override { std::remove(path.c_str()); }
};

TEST_F(EventFile, RoundTripWithGroundTruth) {
  Recording r;
  r.width = 20;
  r.height = 10;
  r.has_ground_truth = true;
  r.events = {{1, 2, 3, 1, Eye::left, 4}, {1, 5, 3, 1, Eye::right, kUnknownDisparity}, {7, 19, 9, 0, Eye::left, 0}};
  write_recording(path, r);
  EXPECT_EQ(std::filesystem::file_size(path), 24u + 3 * 16u);
  const Recording back = read_recording(path);
  EXPECT_EQ(back.width, 20);
  EXPECT_EQ(back.height, 10);
  EXPECT_TRUE(back.has_ground_truth);
  EXPECT_EQ(back.events, r.events);
}

void expect_rejected(const std::vector<std::uint8_t>& bytes, const std::string& needle) {
  try {
    parse_recording(bytes, "rec.svpevt");
    FAIL() << "accepted; wanted " << needle;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("rec.svpevt: ", 0), 0u) << e.what();
  }
}

TEST_F(EventFile, BadFilesNameTheProblem) {
  Recording r;
  r.width = 8;
  r.height = 8;
  r.events = {{1, 2, 3, 1, Eye::left, kUnknownDisparity}, {2, 4, 4, 0, Eye::right, kUnknownDisparity}};
  write_recording(path, r);
  const std::vector<std::uint8_t> good = read_file(path);
  ASSERT_NO_THROW(parse_recording(good, "rec.svpevt"));

  std::vector<std::uint8_t> b = good;
  b[0] = 'X';
  expect_rejected(b, "not a stereovp event file");
  b = good;
  b.pop_back();
  expect_rejected(b, "header says 2 events");
  b = good;
  b[24 + 16 + 8] = 8;  // event 1: x = 8 on an 8-wide sensor
  expect_rejected(b, "event 1: pixel (8, 4) is outside the sensor");
  b = good;
  b[24 + 16] = 0;  // event 1 at t = 0, before event 0's t = 1
  expect_rejected(b, "event 1: time 0 us is before");
  b = good;
  b[24 + 13] = 2;  // eye 2
  expect_rejected(b, "event 0: polarity and eye must be 0 or 1");
  b = good;
  b[8] = 0;
  b[9] = 0;  // width 0
  expect_rejected(b, "sensor size 0x8");
  EXPECT_THROW(read_recording(path + ".missing"), std::invalid_argument);
}

}  // namespace
}  // namespace stereovp::kernels::aer
