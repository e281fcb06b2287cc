// Which image files stereovp hands to OpenCV's decoders, judged by their
// first bytes. Debian's OpenCV also decodes DICOM (GDCM), JPEG 2000, OpenEXR
// and every format GDAL knows; GDCM asserts (the process aborts) on a corrupt
// header and GDAL copies each buffer to a temporary file first. The formats
// below are the ones a camera or a stereo data set delivers, and their
// decoders report corrupt data as an error.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

namespace stereovp {

inline constexpr const char* kDecodableImageFormats = "PNG, JPEG, TIFF, BMP, WebP or PNM (P1-P6)";

/// @brief The format's name when `head` (a file's first bytes) starts one of
/// kDecodableImageFormats, else nullptr.
inline const char* decodable_image_format(const uint8_t* head, std::size_t n) {
    const auto starts = [&](const char* magic, std::size_t len, std::size_t at = 0) {
        return n >= at + len && std::memcmp(head + at, magic, len) == 0;
    };
    // OpenCV picks the first decoder that claims the bytes, and the DICOM one
    // looks at offset 128, behind any of the magic numbers below.
    if (starts("DICM", 4, 128)) return nullptr;
    if (starts("\x89PNG\r\n\x1a\n", 8)) return "PNG";
    if (starts("\xff\xd8\xff", 3)) return "JPEG";
    if (starts("II*\0", 4) || starts("MM\0*", 4)) return "TIFF";
    if (starts("BM", 2)) return "BMP";
    if (starts("RIFF", 4) && starts("WEBP", 4, 8)) return "WebP";
    // As OpenCV's PNM decoder claims it: P1..P6 and white space.
    if (n >= 3 && head[0] == 'P' && head[1] >= '1' && head[1] <= '6' && std::strchr(" \t\n\v\f\r", head[2]) &&
        head[2] != '\0')
        return "PNM";
    return nullptr;
}

/// @brief decodable_image_format of the first bytes of the file at `path`
/// (nullptr when it cannot be read).
inline const char* decodable_image_file(const std::string& path) {
    uint8_t head[132] = {};
    std::ifstream in(path, std::ios::binary);
    in.read(reinterpret_cast<char*>(head), sizeof head);
    return decodable_image_format(head, std::size_t(in.gcount()));
}

}  // namespace stereovp
