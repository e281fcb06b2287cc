// The image loader on arbitrary bytes: the native PGM and raw readers, the
// dlopen'ed OpenCV module's decoders and resize behind --load FILE@BUFFER:WxH
// (the harness lives in build/bin so that the module is found as stereovp
// finds it), and the --load/--dump option parsers. Each gives a result that
// matches its spec or an InputError, nothing else.
#include <cstdint>
#include <cstdlib>
#include <string>

#include <opencv2/core/utility.hpp>
#include <opencv2/core/utils/logger.hpp>

#include "platform/config.h"
#include "platform/image_io.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

void decode(stereovp::fuzz::FuzzInput& in, bool raw) {
    stereovp::LoadSpec spec;
    spec.file = raw ? "fuzz.raw" : "fuzz.img";
    // Small target sizes (or none): the resize runs on every decoded image.
    const uint8_t w = in.take<uint8_t>(), h = in.take<uint8_t>();
    if (w && h) spec.width = w, spec.height = h;
    const std::string bytes = in.rest();
    try {
        const stereovp::GreyImage img = stereovp::decode_image(std::vector<uint8_t>(bytes.begin(), bytes.end()), spec);
        if (img.width < 1 || img.height < 1 || img.pixels.size() != std::size_t(img.width) * std::size_t(img.height))
            std::abort();
        if (spec.width && (img.width != spec.width || img.height != spec.height)) std::abort();
    } catch (const stereovp::InputError&) {
    }
}

void parse_options(stereovp::fuzz::FuzzInput& in) {
    const std::string text = in.rest();
    try {
        const stereovp::LoadSpec l = stereovp::parse_load(text);
        if (l.width < 0 || l.width > 65535 || l.height < 0 || l.height > 65535 || (l.width == 0) != (l.height == 0))
            std::abort();
    } catch (const stereovp::InputError&) {
    }
    try {
        const stereovp::DumpSpec d = stereovp::parse_dump(text);
        if (d.width < 1 || d.width > 65535 || d.height < 1 || d.height > 65535 || d.file.empty()) std::abort();
    } catch (const stereovp::InputError&) {
    }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    // The decoders honour this limit; a fuzzer's 30000 x 30000 header would
    // otherwise ask for a gigabyte per input. The CLI keeps OpenCV's default.
    setenv("OPENCV_IO_MAX_IMAGE_PIXELS", "4194304", 1);
    cv::setNumThreads(1);
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);  // corrupt files are the point
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    stereovp::fuzz::FuzzInput in(data, size);
    const uint8_t mode = in.take<uint8_t>();
    if (mode & 1)
        parse_options(in);
    else
        decode(in, mode & 2);
    return 0;
}
