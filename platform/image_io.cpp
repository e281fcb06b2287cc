#include "platform/image_io.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <string_view>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "models/common/input_file.h"
#include "platform/config.h"
#include "platform/output_file.h"
#include "platform/platform.h"

namespace stereovp {

namespace {

const char* const kFormats = "png8, pgm8, raw8, jet, jetN (e.g. jet64)";
constexpr uint64_t kMaxImageFile = uint64_t{1} << 30;

// "jetN": N >= 1, the largest valid value; 0 for plain "jet"; -1 for anything else.
int jet_range(const std::string& format) {
    if (format.rfind("jet", 0) != 0) return -1;
    if (format.size() == 3) return 0;
    char* end = nullptr;
    const long n = std::strtol(format.c_str() + 3, &end, 10);
    return *end == '\0' && n >= 1 && n <= 255 ? int(n) : -1;
}

uint64_t parse_address(const std::string& text, const std::string& option) {
    // strtoull would take "-1" as 2^64-1 and saturate what does not fit 64 bits.
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(text.c_str(), &end, 0);
    if (text.empty() || !std::isxdigit(static_cast<unsigned char>(text[0])) || *end != '\0' || errno == ERANGE)
        throw InputError(option + ": '" + text + "' is not a 64-bit address (e.g. 0x10000000)");
    return v;
}

// One dimension of "WxH": 1..65535 in plain decimal, checked as text so that
// no value wraps on its way to int.
bool parse_dimension(const std::string& text, int& out) {
    if (text.empty() || text.size() > 5 || text.find_first_not_of("0123456789") != std::string::npos) return false;
    const long v = std::stol(text);
    if (v < 1 || v > 65535) return false;
    out = static_cast<int>(v);
    return true;
}

void parse_size(const std::string& text, const std::string& option, int& w, int& h) {
    const auto x = text.find('x');
    if (x == std::string::npos || !parse_dimension(text.substr(0, x), w) || !parse_dimension(text.substr(x + 1), h))
        throw InputError(option + ": '" + text + "' is not a size WIDTHxHEIGHT, each 1..65535 (e.g. 640x480)");
}

}  // namespace

LoadSpec parse_load(const std::string& text) {
    const std::string option = "--load " + text;
    const auto at = text.rfind('@');
    if (at == std::string::npos || at == 0)
        throw InputError(option + ": expected FILE@ADDR[:WxH], e.g. left.png@0x10000000:640x480");
    LoadSpec s;
    s.file = text.substr(0, at);
    std::string rest = text.substr(at + 1);
    const auto colon = rest.find(':');
    if (colon != std::string::npos) {
        parse_size(rest.substr(colon + 1), option, s.width, s.height);
        rest = rest.substr(0, colon);
    }
    s.address = parse_address(rest, option);
    return s;
}

DumpSpec parse_dump(const std::string& text) {
    const std::string option = "--dump " + text;
    const auto at = text.find('@');
    const auto c1 = text.find(':');
    const auto c2 = c1 == std::string::npos ? c1 : text.find(':', c1 + 1);
    if (at == std::string::npos || c2 == std::string::npos || c2 > at || at + 1 == text.size())
        throw InputError(option + ": expected ADDR:WxH:FORMAT@FILE, e.g. 0x12000000:640x480:png8@disparity.png");
    DumpSpec s;
    s.address = parse_address(text.substr(0, c1), option);
    parse_size(text.substr(c1 + 1, c2 - c1 - 1), option, s.width, s.height);
    s.format = text.substr(c2 + 1, at - c2 - 1);
    s.file = text.substr(at + 1);
    if (s.format != "png8" && s.format != "pgm8" && s.format != "raw8" && jet_range(s.format) < 0)
        throw InputError(option + ": unknown format '" + s.format + "' (known: " + kFormats + ")");
    return s;
}

cv::Mat decode_image(const std::vector<uint8_t>& bytes, const LoadSpec& spec) {
    const std::string option = "--load " + spec.file;
    cv::Mat img;
    try {
        img = cv::imdecode(bytes, cv::IMREAD_GRAYSCALE);
        if (img.empty()) throw InputError(option + ": cannot read the file as an image");
        if (spec.width && (img.cols != spec.width || img.rows != spec.height)) {
            const bool shrink = spec.width < img.cols && spec.height < img.rows;
            cv::Mat resized;
            cv::resize(img, resized, cv::Size(spec.width, spec.height), 0, 0, shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
            img = resized;
        }
    } catch (const cv::Exception& e) {
        // OpenCV's own limits (e.g. more pixels than OPENCV_IO_MAX_IMAGE_PIXELS) and corrupt data.
        throw InputError(option + ": cannot read the file as an image (OpenCV: " + e.err + ")");
    }
    if (!img.isContinuous()) img = img.clone();
    return img;
}

std::pair<int, int> load_image(Platform& platform, const LoadSpec& spec) {
    const std::string option = "--load " + spec.file;
    auto stored = [&](const std::string& why, int w, int h) {
        return InputError(option + " (" + std::to_string(w) + "x" + std::to_string(h) + "): " + why);
    };
    // With a size given, the destination is known before any pixel is decoded or resized.
    if (spec.width) {
        try {
            platform.check_memory_range(spec.address, uint64_t(spec.width) * uint64_t(spec.height));
        } catch (const InputError& e) {
            throw stored(e.what(), spec.width, spec.height);
        }
    }
    std::vector<uint8_t> bytes;
    try {
        bytes = read_input_file(spec.file, kMaxImageFile);
    } catch (const InputFileError& e) {
        throw InputError(option + ": cannot read the file as an image: " + e.what());
    }
    const cv::Mat img = decode_image(bytes, spec);
    try {
        platform.debug_access(spec.address, img.data, img.total(), true);
    } catch (const InputError& e) {
        throw stored(e.what(), img.cols, img.rows);
    }
    return {img.cols, img.rows};
}

void check_dump(Platform& platform, const DumpSpec& spec) {
    try {
        platform.check_memory_range(spec.address, uint64_t(spec.width) * uint64_t(spec.height));
    } catch (const InputError& e) {
        throw InputError("--dump " + spec.file + ": " + e.what());
    }
    check_output_path("--dump", spec.file);
}

void dump_image(Platform& platform, const DumpSpec& spec) {
    cv::Mat img(spec.height, spec.width, CV_8UC1);
    platform.debug_access(spec.address, img.data, img.total(), false);
    // Encoded by format, not by the file name's extension.
    std::vector<uint8_t> bytes;
    bool ok = true;
    if (spec.format == "raw8") {
        bytes.assign(img.data, img.data + img.total());
    } else if (spec.format.rfind("jet", 0) == 0) {
        double max = jet_range(spec.format);
        if (max == 0) cv::minMaxLoc(img, nullptr, &max);
        cv::Mat scaled, colour;
        img.convertTo(scaled, CV_8U, max > 0 ? 255.0 / max : 1.0);
        cv::applyColorMap(scaled, colour, cv::COLORMAP_JET);
        if (jet_range(spec.format) > 0) colour.setTo(cv::Scalar(0, 0, 0), img > max);  // invalid: black
        ok = cv::imencode(".png", colour, bytes);
    } else {
        ok = cv::imencode(spec.format == "pgm8" ? ".pgm" : ".png", img, bytes);
    }
    if (!ok) throw InputError("--dump " + spec.file + ": OpenCV could not encode the image as " + spec.format);
    write_output_file("--dump", spec.file,
                      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace stereovp
