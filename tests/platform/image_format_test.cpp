// Which bytes go to OpenCV's decoders: every format OpenCV itself writes for
// the listed extensions is recognised, a DICOM preamble behind any of them is
// not (OpenCV would hand it to GDCM), nor a PNM magic OpenCV does not claim.
#include "platform/image_format.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <string>
#include <vector>

namespace stereovp {
namespace {

std::vector<uint8_t> encoded(const std::string& ext) {
    cv::Mat m(9, 13, ext == ".ppm" ? CV_8UC3 : CV_8UC1);
    cv::randu(m, 0, 255);
    std::vector<uint8_t> bytes;
    EXPECT_TRUE(cv::imencode(ext, m, bytes)) << ext;
    return bytes;
}

TEST(ImageFormat, RecognisesWhatOpenCvWrites) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {".png", "PNG"}, {".jpg", "JPEG"}, {".tif", "TIFF"}, {".bmp", "BMP"},
        {".webp", "WebP"}, {".pgm", "PNM"}, {".pbm", "PNM"}, {".ppm", "PNM"}};
    for (const auto& [ext, name] : cases) {
        std::vector<uint8_t> bytes = encoded(ext);
        const char* format = decodable_image_format(bytes.data(), bytes.size());
        ASSERT_NE(format, nullptr) << ext;
        EXPECT_EQ(std::string(format), name) << ext;
        bytes.resize(std::max<std::size_t>(bytes.size(), 132));
        std::copy_n("DICM", 4, bytes.begin() + 128);
        EXPECT_EQ(decodable_image_format(bytes.data(), bytes.size()), nullptr) << ext << " with a DICOM preamble";
    }
}

TEST(ImageFormat, RefusesWhatItDoesNotKnow) {
    const std::vector<std::string> refused = {"", "P", "P5", "P55 33", "P7\n", "Pf\n", "#?RADIANCE\n",
                                              std::string("\x76\x2f\x31\x01", 4), std::string("RIFF\0\0\0\0WAVE", 12)};
    for (const std::string& s : refused)
        EXPECT_EQ(decodable_image_format(reinterpret_cast<const uint8_t*>(s.data()), s.size()), nullptr) << s.substr(0, 4);
    EXPECT_EQ(decodable_image_file("/no/such/file.png"), nullptr);
}

}  // namespace
}  // namespace stereovp
