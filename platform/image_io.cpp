#include "platform/image_io.h"

#include <cstdlib>
#include <fstream>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "platform/config.h"
#include "platform/platform.h"

namespace stereovp {

namespace {

const char* const kFormats = "png8, pgm8, raw8, jet, jetN (e.g. jet64)";

// "jetN": N >= 1, the largest valid value; 0 for plain "jet"; -1 for anything else.
int jet_range(const std::string& format) {
    if (format.rfind("jet", 0) != 0) return -1;
    if (format.size() == 3) return 0;
    char* end = nullptr;
    const long n = std::strtol(format.c_str() + 3, &end, 10);
    return *end == '\0' && n >= 1 && n <= 255 ? int(n) : -1;
}

uint64_t parse_address(const std::string& text, const std::string& option) {
    char* end = nullptr;
    const unsigned long long v = std::strtoull(text.c_str(), &end, 0);
    if (text.empty() || *end != '\0') throw InputError(option + ": '" + text + "' is not an address (e.g. 0x10000000)");
    return v;
}

// "WxH" with both in 1..65535.
void parse_size(const std::string& text, const std::string& option, int& w, int& h) {
    const auto x = text.find('x');
    char* e1 = nullptr;
    char* e2 = nullptr;
    if (x != std::string::npos) {
        w = static_cast<int>(std::strtol(text.substr(0, x).c_str(), &e1, 10));
        h = static_cast<int>(std::strtol(text.c_str() + x + 1, &e2, 10));
    }
    if (x == std::string::npos || x == 0 || *e1 != '\0' || *e2 != '\0' || w < 1 || h < 1 || w > 65535 || h > 65535)
        throw InputError(option + ": '" + text + "' is not a size WIDTHxHEIGHT (e.g. 640x480)");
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

std::pair<int, int> load_image(Platform& platform, const LoadSpec& spec) {
    cv::Mat img = cv::imread(spec.file, cv::IMREAD_GRAYSCALE);
    if (img.empty()) throw InputError("--load " + spec.file + ": cannot read the file as an image");
    if (spec.width && (img.cols != spec.width || img.rows != spec.height)) {
        const bool shrink = spec.width < img.cols && spec.height < img.rows;
        cv::Mat resized;
        cv::resize(img, resized, cv::Size(spec.width, spec.height), 0, 0, shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
        img = resized;
    }
    if (!img.isContinuous()) img = img.clone();
    try {
        platform.debug_access(spec.address, img.data, img.total(), true);
    } catch (const InputError& e) {
        throw InputError("--load " + spec.file + " (" + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                         "): " + e.what());
    }
    return {img.cols, img.rows};
}

void check_dump(Platform& platform, const DumpSpec& spec) {
    // Reading the range once before the run checks it lies in one memory region.
    std::vector<uint8_t> scratch(static_cast<std::size_t>(spec.width) * spec.height);
    try {
        platform.debug_access(spec.address, scratch.data(), scratch.size(), false);
    } catch (const InputError& e) {
        throw InputError("--dump " + spec.file + ": " + e.what());
    }
    // Fail before the run, not after it, when the file cannot be created.
    std::ofstream probe(spec.file, std::ios::binary | std::ios::app);
    if (!probe) throw InputError("--dump " + spec.file + ": cannot open the file for writing");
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
    std::ofstream out(spec.file, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!ok || !out) throw InputError("--dump " + spec.file + ": cannot write the file");
}

}  // namespace stereovp
