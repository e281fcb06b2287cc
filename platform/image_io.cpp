#include "platform/image_io.h"

#include <cstdlib>
#include <string_view>
#include <vector>

#include "models/common/input_file.h"
#include "platform/config.h"
#include "platform/opencv_module.h"
#include "platform/output_file.h"
#include "platform/pgm.h"
#include "platform/platform.h"

namespace stereovp {

namespace {

const char* const kFormats = "png8, pgm8, raw8, jet, jetN (e.g. jet64), raw16, pgm16";
constexpr uint64_t kMaxImageFile = uint64_t{1} << 30;

int bytes_per_pixel(const std::string& format) { return format == "raw16" || format == "pgm16" ? 2 : 1; }

// "jetN": N >= 1, the largest valid value; 0 for plain "jet"; -1 for anything else.
int jet_range(const std::string& format) {
    if (format.rfind("jet", 0) != 0) return -1;
    if (format.size() == 3) return 0;
    char* end = nullptr;
    const long n = std::strtol(format.c_str() + 3, &end, 10);
    return *end == '\0' && n >= 1 && n <= 255 ? int(n) : -1;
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

std::string bytes_text(uint64_t n) { return std::to_string(n) + " bytes"; }

bool ends_with(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void check_fits(const MemoryTarget& target, int width, int height, const std::string& option) {
    const uint64_t bytes = uint64_t(width) * uint64_t(height);
    if (bytes > target.limit)
        throw InputError(option + ": the " + std::to_string(width) + "x" + std::to_string(height) + " image (" +
                         bytes_text(bytes) + ") does not fit " + target.label + "; give a smaller :WxH");
}

}  // namespace

GreyImage decode_image(std::vector<uint8_t> bytes, const LoadSpec& spec) {
    return decode_image(std::move(bytes), spec, "--load " + spec.file);
}

GreyImage decode_image(std::vector<uint8_t> bytes, const LoadSpec& spec, const std::string& label) {
    const std::string option = label + (spec.target.empty() ? "" : "@" + spec.target);
    if (ends_with(spec.file, ".raw")) {
        if (!spec.width) throw InputError(option + ": a .raw file needs its size, FILE@BUFFER:WxH");
        const uint64_t want = uint64_t(spec.width) * uint64_t(spec.height);
        if (bytes.size() != want)
            throw InputError(option + ": " + spec.file + " holds " + bytes_text(bytes.size()) + ", not the " +
                             std::to_string(spec.width) + "x" + std::to_string(spec.height) + " = " +
                             bytes_text(want) + " of 8-bit raw pixels");
        return GreyImage{spec.width, spec.height, std::move(bytes)};
    }
    try {
        std::optional<GreyImage> pgm = decode_pgm(bytes);
        GreyImage img = pgm ? std::move(*pgm) : opencv_module().decode_grey(bytes);
        if (spec.width && (img.width != spec.width || img.height != spec.height))
            img = opencv_module().resize(img, spec.width, spec.height);
        return img;
    } catch (const SetupError&) {
        throw;
    } catch (const std::runtime_error& e) {
        throw InputError(label + ": " + e.what());
    }
}

LoadSpec parse_load(const std::string& text) {
    const std::string option = "--load " + text;
    const auto at = text.rfind('@');
    if (at == std::string::npos || at == 0 || at + 1 == text.size())
        throw InputError(option + ": expected FILE@BUFFER[:WxH], e.g. left.png@left:640x480");
    LoadSpec s;
    s.file = text.substr(0, at);
    std::string rest = text.substr(at + 1);
    const auto colon = rest.find(':');
    if (colon != std::string::npos) {
        parse_size(rest.substr(colon + 1), option, s.width, s.height);
        rest = rest.substr(0, colon);
    }
    s.target = rest;
    return s;
}

DumpSpec parse_dump(const std::string& text) {
    const std::string option = "--dump " + text;
    const auto at = text.find('@');
    const auto c1 = text.find(':');
    const auto c2 = c1 == std::string::npos ? c1 : text.find(':', c1 + 1);
    if (at == std::string::npos || c2 == std::string::npos || c2 > at || at + 1 == text.size() || c1 == 0)
        throw InputError(option + ": expected BUFFER:WxH:FORMAT@FILE, e.g. disparity:640x480:png8@disparity.png");
    DumpSpec s;
    s.target = text.substr(0, c1);
    parse_size(text.substr(c1 + 1, c2 - c1 - 1), option, s.width, s.height);
    s.format = text.substr(c2 + 1, at - c2 - 1);
    s.file = text.substr(at + 1);
    if (s.format != "png8" && s.format != "pgm8" && s.format != "raw8" && s.format != "raw16" &&
        s.format != "pgm16" && jet_range(s.format) < 0)
        throw InputError(option + ": unknown format '" + s.format + "' (known: " + kFormats + ")");
    return s;
}

MemoryTarget resolve_target(const nlohmann::json& config, const std::string& target, const std::string& option) {
    MemoryTarget t;
    const auto& buffers = config.value("buffers", nlohmann::json::object());
    if (target.empty() || !buffers.contains(target) || target.front() == '_') {
        std::string names;
        for (const auto& [name, b] : buffers.items())
            if (name.front() != '_') names += (names.empty() ? "" : ", ") + name;
        throw InputError(option + ": no buffer '" + target + "' in the config (" +
                         (names.empty() ? "it has no buffers: add a `buffers:` section" : "buffers: " + names) + ")");
    }
    const auto& b = buffers.at(target);
    t.address = b.at("base").get<uint64_t>();
    t.limit = b.at("size").get<uint64_t>();
    t.label = "buffer " + target + " (" + bytes_text(t.limit) + ")";
    return t;
}

GreyImage read_frame_file(const std::string& file, int width, int height, const std::string& label) {
    std::vector<uint8_t> bytes;
    try {
        bytes = read_input_file(file, kMaxImageFile);
    } catch (const InputFileError& e) {
        throw InputError(label + ": cannot read the file as an image: " + e.what());
    }
    LoadSpec spec;
    spec.file = file;
    spec.width = width;
    spec.height = height;
    return decode_image(std::move(bytes), spec, label);
}

std::vector<uint8_t> decode_grey(const std::string& file, int& width, int& height) {
    GreyImage img = read_frame_file(file, 0, 0, file);
    width = img.width;
    height = img.height;
    return std::move(img.pixels);
}

std::pair<int, int> load_image(Platform& platform, const LoadSpec& spec) {
    const std::string option = "--load " + spec.file + "@" + spec.target;
    const MemoryTarget target = resolve_target(platform.config(), spec.target, option);
    const bool data = ends_with(spec.file, ".bin");
    if (data && spec.width) throw InputError(option + ": a .bin file is stored as it is: no :WxH");
    // With a size given, whether it fits is known before any pixel is decoded or resized.
    if (spec.width) check_fits(target, spec.width, spec.height, option);
    std::vector<uint8_t> bytes;
    try {
        bytes = read_input_file(spec.file, kMaxImageFile);
    } catch (const InputFileError& e) {
        throw InputError("--load " + spec.file + ": cannot read the file" + (data ? "" : " as an image") + ": " +
                         e.what());
    }
    if (data) {
        if (bytes.size() > target.limit)
            throw InputError(option + ": " + spec.file + " (" + bytes_text(bytes.size()) + ") does not fit " +
                             target.label);
        try {
            platform.debug_access(target.address, bytes.data(), bytes.size(), true);
        } catch (const InputError& e) {
            throw InputError("--load " + spec.file + ": " + e.what());
        }
        return {0, 0};
    }
    GreyImage img = decode_image(std::move(bytes), spec);
    check_fits(target, img.width, img.height, option);
    try {
        platform.debug_access(target.address, img.pixels.data(), img.pixels.size(), true);
    } catch (const InputError& e) {
        throw InputError("--load " + spec.file + " (" + std::to_string(img.width) + "x" + std::to_string(img.height) +
                         "): " + e.what());
    }
    return {img.width, img.height};
}

void check_dump(const nlohmann::json& config, const DumpSpec& spec) {
    const std::string option = "--dump " + spec.target + ":" + std::to_string(spec.width) + "x" +
                               std::to_string(spec.height);
    const MemoryTarget target = resolve_target(config, spec.target, option);
    const uint64_t bytes = uint64_t(spec.width) * uint64_t(spec.height) * bytes_per_pixel(spec.format);
    if (bytes > target.limit)
        throw InputError(option + ": " + bytes_text(bytes) + " is more than " + target.label + " holds");
    // The validator keeps buffers inside their memory: only the file can still fail, so try it now.
    check_output_path("--dump", spec.file);
}

void dump_image(Platform& platform, const DumpSpec& spec) {
    const MemoryTarget target = resolve_target(platform.config(), spec.target, "--dump " + spec.target);
    const uint64_t pixels = uint64_t(spec.width) * uint64_t(spec.height);
    GreyImage img{spec.width, spec.height, std::vector<uint8_t>(pixels * bytes_per_pixel(spec.format))};
    platform.debug_access(target.address, img.pixels.data(), img.pixels.size(), false);
    // Encoded by format, not by the file name's extension.
    std::vector<uint8_t> bytes;
    if (spec.format == "raw8" || spec.format == "raw16") {
        bytes = img.pixels;
    } else if (spec.format == "pgm16") {
        const std::string header = "P5\n" + std::to_string(spec.width) + " " + std::to_string(spec.height) + "\n65535\n";
        bytes.assign(header.begin(), header.end());
        bytes.reserve(bytes.size() + img.pixels.size());
        for (uint64_t i = 0; i < pixels; ++i) {  // memory: little-endian; PGM: most significant byte first
            bytes.push_back(img.pixels[2 * i + 1]);
            bytes.push_back(img.pixels[2 * i]);
        }
    } else if (spec.format == "pgm8") {
        bytes = encode_pgm(img);
    } else if (spec.format == "png8") {
        bytes = opencv_module().encode_png(img);
    } else {
        bytes = opencv_module().encode_jet_png(img, jet_range(spec.format));
    }
    write_output_file("--dump", spec.file, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace stereovp
