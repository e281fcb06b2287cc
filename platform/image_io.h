// Images into and out of simulated memory without a file system:
// `stereovp run --load FILE@BUFFER[:WxH] --dump BUFFER:WxH:FORMAT@FILE`.
#pragma once
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "platform/grey_image.h"

namespace stereovp {

class Platform;

/// @brief --load FILE@TARGET[:WxH]: an image file converted to 8-bit grey,
/// resized to WxH if given (INTER_AREA when shrinking, else bilinear), stored
/// row-major with stride = width. TARGET is a buffer of the config's
/// `buffers:`. PGM (P5, maxval 255) and `.raw` files (8-bit,
/// exactly W x H bytes, :WxH required) are read natively; the formats of
/// platform/image_format.h, and resizing, go through the OpenCV module.
/// A `.bin` file is data, not an image: its bytes are stored as they are (no
/// :WxH), e.g. a calibration block from `stereovp calibrate --params`.
struct LoadSpec {
    std::string file;
    std::string target;
    int width = 0, height = 0;  ///< 0: the file's own size
};

/// @brief --dump TARGET:WxH:FORMAT@FILE: W x H pixels read after the run.
/// 8-bit formats (W x H bytes): pgm8 and raw8 (natively), png8 (the bytes as
/// 8-bit grey), jet (colour PNG: values scaled so the largest maps to 255,
/// then cv::COLORMAP_JET), jetN (0..N scaled to the colour map, values above
/// N black: jet64 shows a D = 64 disparity map with its invalid 65 in black).
/// 16-bit formats (W x H little-endian 16-bit words, e.g. StereoBM's Q12.4
/// disparities), natively: raw16 (the words as they are in memory) and pgm16
/// (P5, maxval 65535, big-endian as PGM has it; OpenCV and `stereovp eval`
/// read it).
struct DumpSpec {
    std::string target;
    int width = 0, height = 0;
    std::string format;
    std::string file;
};

/// Parse the option text; InputError naming the option on bad syntax or format.
LoadSpec parse_load(const std::string& text);
DumpSpec parse_dump(const std::string& text);

/// @brief Where a --load/--dump TARGET lies: a named buffer, whose size bounds the image.
struct MemoryTarget {
    uint64_t address = 0;
    uint64_t limit = 0;  ///< bytes available
    std::string label;   ///< "buffer left (307200 bytes)"
};
/// InputError for an unknown buffer name, listing the config's buffers.
MemoryTarget resolve_target(const nlohmann::json& config, const std::string& target, const std::string& option);

/// A file's bytes as 8-bit grey, resized as the spec says: .raw and PGM
/// natively, the rest through the OpenCV module. InputError naming spec.file
/// for anything that cannot or will not be decoded (OpenCV's pixel limit too).
GreyImage decode_image(std::vector<uint8_t> bytes, const LoadSpec& spec);
/// The same, with `label` opening every message instead of "--load FILE".
GreyImage decode_image(std::vector<uint8_t> bytes, const LoadSpec& spec, const std::string& label);
/// A file read and decoded to width x height grey (a camera's frame); InputError opening with `label`.
GreyImage read_frame_file(const std::string& file, int width, int height, const std::string& label);
/// The file at its own size, as read_frame_file (labelled by its name), its
/// size in width and height: BuildContext::decode_image.
std::vector<uint8_t> decode_grey(const std::string& file, int& width, int& height);

/// Reads (a regular file of at most 1 GiB) and converts the file (InputError:
/// unreadable, larger than its buffer, a :WxH that does not fit checked before
/// decoding). Returns the stored W x H ({0, 0} for a .bin file, stored
/// byte for byte).
std::pair<int, int> load_image(Platform& platform, const LoadSpec& spec);
/// Checks a dump's buffer, size and file before the run, so a bad one fails in a second.
void check_dump(const nlohmann::json& config, const DumpSpec& spec);
void dump_image(Platform& platform, const DumpSpec& spec);

}  // namespace stereovp
