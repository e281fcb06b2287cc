#include "tools/pfm.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace stereovp::eval {

namespace {

[[noreturn]] void bad(const std::string& path, const std::string& what) {
    throw std::invalid_argument("'" + path + "' is not a readable PFM file: " + what);
}

float decode(const unsigned char* b, bool little_endian) {
    const uint32_t bits = little_endian ? uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24
                                        : uint32_t(b[3]) | uint32_t(b[2]) << 8 | uint32_t(b[1]) << 16 | uint32_t(b[0]) << 24;
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

}  // namespace

bool is_pfm(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char magic[2] = {};
    return in.read(magic, 2) && magic[0] == 'P' && (magic[1] == 'f' || magic[1] == 'F');
}

cv::Mat read_pfm(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) bad(path, "cannot open it");
    std::string magic;
    long long width = 0, height = 0;
    double scale = 0;
    if (!(in >> magic >> width >> height >> scale)) bad(path, "the header is not 'Pf|PF WIDTH HEIGHT SCALE'");
    if (magic != "Pf" && magic != "PF") bad(path, "magic '" + magic + "' is neither Pf nor PF");
    if (width <= 0 || height <= 0 || width > 65535 || height > 65535)
        bad(path, "size " + std::to_string(width) + "x" + std::to_string(height) + " is outside 1..65535");
    if (scale == 0) bad(path, "the scale is 0 (its sign gives the byte order)");
    in.get();  // the single whitespace character that ends the header
    const int channels = magic == "PF" ? 3 : 1;
    const std::size_t row_bytes = std::size_t(width) * channels * 4;
    std::vector<unsigned char> row(row_bytes);
    cv::Mat out(int(height), int(width), CV_32F);
    for (long long y = height - 1; y >= 0; --y) {  // the file's first row is the image's bottom row
        if (!in.read(reinterpret_cast<char*>(row.data()), std::streamsize(row_bytes)))
            bad(path, "the data ends before " + std::to_string(height) + " rows of " + std::to_string(width));
        float* dst = out.ptr<float>(int(y));
        for (long long x = 0; x < width; ++x) dst[x] = decode(&row[std::size_t(x) * channels * 4], scale < 0);
    }
    return out;
}

}  // namespace stereovp::eval
