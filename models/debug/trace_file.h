#pragma once
#include <cstdio>
#include <stdexcept>
#include <string>

#include "models/common/close_output.h"

namespace stereovp {

/// @brief A text trace written as the run goes; throws if it cannot be created.
class TraceFile {
public:
    explicit TraceFile(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "w")) {
        if (!file_) throw std::runtime_error(path + ": cannot create trace file");
    }
    ~TraceFile() {
        if (file_) std::fclose(file_);
    }
    TraceFile(const TraceFile&) = delete;
    TraceFile& operator=(const TraceFile&) = delete;
    /// The open file; null after close().
    std::FILE* get() const { return file_; }
    /// Closes the file; throws "PATH: write error: ..." when the disk did not take it all.
    void close() {
        if (!file_) return;
        std::FILE* file = file_;
        file_ = nullptr;
        close_output(file, path_);
    }

private:
    std::string path_;
    std::FILE* file_;
};

/// Simulated time in picoseconds as microseconds with 6 decimals (ps resolution).
inline std::string format_us(unsigned long long ps) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%llu.%06llu", ps / 1000000ull, ps % 1000000ull);
    return buf;
}

}  // namespace stereovp
