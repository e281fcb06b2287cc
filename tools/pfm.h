// Portable float map (PFM): Middlebury 2014's ground-truth format.
#pragma once

#include <string>

#include <opencv2/core.hpp>

namespace stereovp::eval {

/// Reads a greyscale ("Pf") or colour ("PF", first channel kept) PFM file as
/// CV_32F, top row first (the file stores the bottom row first; a negative
/// scale means little-endian floats). Throws std::invalid_argument naming the
/// file and the problem for anything else (bad header, short data).
cv::Mat read_pfm(const std::string& path);

/// True if the file starts with a PFM magic ("Pf" or "PF").
bool is_pfm(const std::string& path);

}  // namespace stereovp::eval
