// Reading an input file the user names (firmware, image) without trusting it.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace stereovp {

/// @brief An input file that is missing, not a regular file, too large or unreadable.
class InputFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The whole of `path`, which must be a regular file of at most `max_bytes`:
/// a directory opens as a stream on Linux and a device such as /dev/zero never
/// ends. Throws InputFileError with the reason (no file name).
std::vector<uint8_t> read_input_file(const std::string& path, uint64_t max_bytes);

}  // namespace stereovp
