// The native PGM reader and writer against OpenCV's (an independent implementation).
#include "platform/pgm.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <random>
#include <stdexcept>
#include <string>

namespace stereovp {
namespace {

GreyImage random_image(int w, int h, unsigned seed) {
    std::mt19937 rng(seed);
    GreyImage img{w, h, std::vector<uint8_t>(std::size_t(w) * h)};
    for (auto& p : img.pixels) p = static_cast<uint8_t>(rng());
    return img;
}

std::vector<uint8_t> bytes(const std::string& s) { return {s.begin(), s.end()}; }
std::optional<GreyImage> decode(std::vector<uint8_t> file) { return decode_pgm(file); }

TEST(Pgm, ReadsWhatOpenCvWrites) {
    const GreyImage img = random_image(37, 11, 1);
    const cv::Mat m(img.height, img.width, CV_8UC1, const_cast<uint8_t*>(img.pixels.data()));
    std::vector<uint8_t> file;
    ASSERT_TRUE(cv::imencode(".pgm", m, file));
    const auto got = decode_pgm(file);
    ASSERT_TRUE(got);
    EXPECT_EQ(got->width, 37);
    EXPECT_EQ(got->height, 11);
    EXPECT_EQ(got->pixels, img.pixels);
}

TEST(Pgm, OpenCvReadsWhatItWrites) {
    const GreyImage img = random_image(64, 3, 2);
    const cv::Mat m = cv::imdecode(encode_pgm(img), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(m.type(), CV_8UC1);
    ASSERT_EQ(m.cols, 64);
    ASSERT_EQ(m.rows, 3);
    EXPECT_TRUE(std::equal(img.pixels.begin(), img.pixels.end(), m.data));
}

TEST(Pgm, HeaderCommentsAndWhitespace) {
    const auto got = decode(bytes("P5 # made by hand\n2\t# width\n 1\n255\n\x07\x08"));
    ASSERT_TRUE(got);
    EXPECT_EQ(got->pixels, (std::vector<uint8_t>{7, 8}));
}

TEST(Pgm, LeavesOtherFilesToOpenCvAndRejectsShortData) {
    EXPECT_FALSE(decode(bytes("\x89PNG\r\n")));
    EXPECT_FALSE(decode(bytes("P2\n2 1\n255\n1 2\n"))) << "ASCII PGM";
    EXPECT_FALSE(decode(bytes("P5\n2 1\n65535\n"))) << "16-bit PGM";
    EXPECT_THROW(decode(bytes("P5\n4 4\n255\n\1\2\3")), std::runtime_error);
    auto trailing = bytes("P5\n2 1\n255\n\5\6\7");
    EXPECT_EQ(decode_pgm(trailing)->pixels, (std::vector<uint8_t>{5, 6})) << "bytes after the image are not pixels";
}

}  // namespace
}  // namespace stereovp
