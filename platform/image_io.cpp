#include "platform/image_io.h"

#include <sys/stat.h>

#include <cstdlib>
#include <fstream>
#include <vector>

#include "platform/config.h"
#include "platform/opencv_module.h"
#include "platform/output_file.h"
#include "platform/pgm.h"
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

std::string bytes_text(uint64_t n) { return std::to_string(n) + " bytes"; }

bool ends_with(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

GreyImage decode(const std::string& file, std::vector<uint8_t>& bytes, const LoadSpec& spec,
                 const std::string& option) {
    if (ends_with(file, ".raw")) {
        if (!spec.width) throw InputError(option + ": a .raw file needs its size, FILE@BUFFER:WxH");
        const uint64_t want = uint64_t(spec.width) * uint64_t(spec.height);
        if (bytes.size() != want)
            throw InputError(option + ": " + file + " holds " + bytes_text(bytes.size()) + ", not the " +
                             std::to_string(spec.width) + "x" + std::to_string(spec.height) + " = " +
                             bytes_text(want) + " of 8-bit raw pixels");
        return GreyImage{spec.width, spec.height, std::move(bytes)};
    }
    try {
        if (auto pgm = decode_pgm(bytes)) return *pgm;
        return opencv_module().read_grey(file);
    } catch (const SetupError&) {
        throw;
    } catch (const std::runtime_error& e) {
        throw InputError("--load " + file + ": " + e.what());
    }
}

}  // namespace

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
    if (s.format != "png8" && s.format != "pgm8" && s.format != "raw8" && jet_range(s.format) < 0)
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

std::pair<int, int> load_image(Platform& platform, const LoadSpec& spec) {
    const std::string option = "--load " + spec.file + "@" + spec.target;
    const MemoryTarget target = resolve_target(platform.config(), spec.target, option);
    struct stat st;
    std::ifstream in(spec.file, std::ios::binary);
    if (stat(spec.file.c_str(), &st) != 0 || !S_ISREG(st.st_mode) || !in)
        throw InputError("--load " + spec.file + ": cannot read the file as an image");
    std::vector<uint8_t> bytes(static_cast<std::size_t>(st.st_size));
    if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size())))
        throw InputError("--load " + spec.file + ": cannot read the file as an image");
    GreyImage img = decode(spec.file, bytes, spec, option);
    if (spec.width && (img.width != spec.width || img.height != spec.height))
        img = opencv_module().resize(img, spec.width, spec.height);
    const std::string size = std::to_string(img.width) + "x" + std::to_string(img.height);
    if (img.pixels.size() > target.limit)
        throw InputError(option + ": the " + size + " image (" + bytes_text(img.pixels.size()) + ") does not fit " +
                         target.label + "; give a smaller :WxH");
    try {
        platform.debug_access(target.address, img.pixels.data(), img.pixels.size(), true);
    } catch (const InputError& e) {
        throw InputError("--load " + spec.file + " (" + size + "): " + e.what());
    }
    return {img.width, img.height};
}

void check_dump(const nlohmann::json& config, const DumpSpec& spec) {
    const std::string option = "--dump " + spec.target + ":" + std::to_string(spec.width) + "x" +
                               std::to_string(spec.height);
    const MemoryTarget target = resolve_target(config, spec.target, option);
    const uint64_t bytes = uint64_t(spec.width) * uint64_t(spec.height);
    if (bytes > target.limit)
        throw InputError(option + ": " + bytes_text(bytes) + " is more than " + target.label + " holds");
    // The validator keeps buffers inside their memory: only the file can still fail, so try it now.
    check_output_file(spec.file, "--dump");
}

void dump_image(Platform& platform, const DumpSpec& spec) {
    const MemoryTarget target = resolve_target(platform.config(), spec.target, "--dump " + spec.target);
    GreyImage img{spec.width, spec.height, std::vector<uint8_t>(uint64_t(spec.width) * uint64_t(spec.height))};
    platform.debug_access(target.address, img.pixels.data(), img.pixels.size(), false);
    // Encoded by format, not by the file name's extension.
    std::vector<uint8_t> bytes;
    if (spec.format == "raw8")
        bytes = img.pixels;
    else if (spec.format == "pgm8")
        bytes = encode_pgm(img);
    else if (spec.format == "png8")
        bytes = opencv_module().encode_png(img);
    else
        bytes = opencv_module().encode_jet_png(img, jet_range(spec.format));
    std::ofstream out(spec.file, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw InputError("--dump " + spec.file + ": cannot write the file");
}

}  // namespace stereovp
