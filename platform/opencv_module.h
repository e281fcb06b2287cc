// Everything that needs OpenCV (decoding and encoding compressed images,
// resizing, `stereovp eval` and `calibrate`) lives in a shared module loaded on first use,
// so a run without such images never loads OpenCV's dependency tree.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "platform/grey_image.h"

namespace stereovp {

/// @brief The module's interface (platform/opencv_codec.cpp implements it).
/// Methods throw std::runtime_error with a message for the user.
class OpenCvModule {
public:
    virtual ~OpenCvModule() = default;
    /// A file's bytes in any format OpenCV reads, converted to 8-bit grey;
    /// throws if unreadable or over OpenCV's pixel limit.
    virtual GreyImage decode_grey(const std::vector<uint8_t>& bytes) = 0;
    /// INTER_AREA when shrinking both ways, else bilinear.
    virtual GreyImage resize(const GreyImage& image, int width, int height) = 0;
    virtual std::vector<uint8_t> encode_png(const GreyImage& image) = 0;
    /// Colour PNG: values scaled so `max` (0: the image's largest) maps to 255,
    /// cv::COLORMAP_JET, values above a given max black.
    virtual std::vector<uint8_t> encode_jet_png(const GreyImage& image, int max) = 0;
    /// `stereovp eval ARGS`: prints the metric; returns the exit status.
    virtual int eval(const std::vector<std::string>& args) = 0;
    /// `stereovp calibrate ARGS` (tools/calibrate.h); returns the exit status.
    virtual int calibrate(const std::vector<std::string>& args) = 0;
};

/// The exported factory's name and type.
inline constexpr const char* kOpenCvModuleFactory = "stereovp_opencv_module";
using OpenCvModuleFactory = OpenCvModule* (*)();

/// Loads <prefix>/lib/stereovp/stereovp_opencv.so (install_layout.h) once;
/// SetupError naming the file and the reason if it cannot.
OpenCvModule& opencv_module();

}  // namespace stereovp
