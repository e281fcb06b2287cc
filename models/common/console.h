#pragma once
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

namespace stereovp {

/// @brief Where a device's text output goes: stdout, or a file.
class Console {
public:
    Console() : file_(stdout), owned_(false) {}
    explicit Console(const std::string& path) : file_(std::fopen(path.c_str(), "wb")), owned_(true) {
        if (!file_) throw std::runtime_error(path + ": cannot open for writing");
    }
    ~Console() {
        if (owned_) std::fclose(file_);
    }
    Console(const Console&) = delete;
    Console& operator=(const Console&) = delete;

    void write(std::string_view text) {
        std::fwrite(text.data(), 1, text.size(), file_);
        if (text.find('\n') != std::string_view::npos) std::fflush(file_);
    }
    /// Flushes; false if any write to the file failed (e.g. a full disk).
    bool flush() { return std::fflush(file_) == 0 && !std::ferror(file_); }

private:
    std::FILE* file_;
    bool owned_;
};

}  // namespace stereovp
