// Images into and out of simulated memory without a file system:
// `stereovp run --load FILE@ADDR[:WxH] --dump ADDR:WxH:FORMAT@FILE`.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace stereovp {

class Platform;

/// @brief --load FILE@ADDR[:WxH]: an image file (PNG, PGM, JPG, anything
/// OpenCV reads) converted to 8-bit grey, resized to WxH if given (INTER_AREA
/// when shrinking, else bilinear), stored row-major with stride = width.
struct LoadSpec {
    std::string file;
    uint64_t address = 0;
    int width = 0, height = 0;  ///< 0: the file's own size
};

/// @brief --dump ADDR:WxH:FORMAT@FILE: W x H bytes read after the run.
/// Formats: png8 and pgm8 (the bytes as 8-bit grey), raw8 (the bytes), jet
/// (colour PNG: values scaled so the largest maps to 255, then
/// cv::COLORMAP_JET), jetN (0..N scaled to the colour map, values above N
/// black: jet64 shows a D = 64 disparity map with its invalid 65 in black).
struct DumpSpec {
    uint64_t address = 0;
    int width = 0, height = 0;
    std::string format;
    std::string file;
};

/// Parse the option text; InputError naming the option on bad syntax or format.
LoadSpec parse_load(const std::string& text);
DumpSpec parse_dump(const std::string& text);

/// The file's bytes decoded to 8-bit grey and resized as the spec says
/// (InputError naming spec.file for anything OpenCV cannot or will not decode).
cv::Mat decode_image(const std::vector<uint8_t>& bytes, const LoadSpec& spec);
/// Reads, converts and writes the image into memory (InputError: unreadable
/// file, range outside one memory region, checked before resizing when the
/// size is given). Returns the stored W x H.
std::pair<int, int> load_image(Platform& platform, const LoadSpec& spec);
/// Checks a dump's memory range and its file before the run, so a bad one
/// fails in a second.
void check_dump(Platform& platform, const DumpSpec& spec);
/// Writes the dump after the run; InputError when the file cannot be written.
void dump_image(Platform& platform, const DumpSpec& spec);

}  // namespace stereovp
