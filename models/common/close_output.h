#pragma once
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace stereovp {

/// Closes an output file written with stdio; throws std::runtime_error
/// "PATH: write error: REASON" when the disk did not take all of it. A full
/// disk often shows only here: fclose writes the last buffer.
inline void close_output(std::FILE* file, const std::string& path) {
    const bool written = std::fflush(file) == 0 && !std::ferror(file);
    const int error = errno;
    const bool closed = std::fclose(file) == 0;
    if (!written || !closed) throw std::runtime_error(path + ": write error: " + std::strerror(written ? errno : error));
}

}  // namespace stereovp
