// Image I/O of the golden-output tools (stereovp-*-reference): an 8-bit grey
// image in, an 8-bit map out; a file that cannot be read or written is a
// message naming it and exit status 2.
#pragma once

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include <opencv2/imgcodecs.hpp>

#include "models/kernels/image.h"
#include "platform/image_format.h"
#include "tools/read_image.h"

namespace stereovp::tools {

inline kernels::Image8 read_grey(const char* tool, const char* path) {
    const cv::Mat m = read_image(path, cv::IMREAD_GRAYSCALE);
    if (m.empty()) {
        std::fprintf(stderr, "%s: cannot read image '%s' (expected a %s file)\n", tool, path, kDecodableImageFormats);
        std::exit(2);
    }
    kernels::Image8 img(m.cols, m.rows);
    for (int y = 0; y < m.rows; ++y) std::copy(m.ptr(y), m.ptr(y) + m.cols, img.row(y));
    return img;
}

struct GreyPair {
    kernels::Image8 left, right;
};

/// Both views of a pair; views of different sizes are a message and exit status 2.
inline GreyPair read_pair(const char* tool, const char* left, const char* right) {
    GreyPair pair{read_grey(tool, left), read_grey(tool, right)};
    if (pair.left.width != pair.right.width || pair.left.height != pair.right.height) {
        std::fprintf(stderr, "%s: the images differ in size\n", tool);
        std::exit(2);
    }
    return pair;
}

inline void write_grey(const char* tool, const char* path, const kernels::Image8& img) {
    cv::Mat out(img.height, img.width, CV_8UC1, const_cast<std::uint8_t*>(img.pixels.data()));
    if (!cv::imwrite(path, out)) {
        std::fprintf(stderr, "%s: cannot write '%s'\n", tool, path);
        std::exit(2);
    }
}

}  // namespace stereovp::tools
