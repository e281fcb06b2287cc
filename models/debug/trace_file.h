#pragma once
#include <cstdio>
#include <stdexcept>
#include <string>

namespace stereovp {

/// @brief A text trace written as the run goes; throws if it cannot be created.
class TraceFile {
public:
    explicit TraceFile(const std::string& path) : file_(std::fopen(path.c_str(), "w")) {
        if (!file_) throw std::runtime_error(path + ": cannot create trace file");
    }
    ~TraceFile() { std::fclose(file_); }
    TraceFile(const TraceFile&) = delete;
    TraceFile& operator=(const TraceFile&) = delete;
    std::FILE* get() const { return file_; }

private:
    std::FILE* file_;
};

/// Simulated time in picoseconds as microseconds with 6 decimals (ps resolution).
inline std::string format_us(unsigned long long ps) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%llu.%06llu", ps / 1000000ull, ps % 1000000ull);
    return buf;
}

}  // namespace stereovp
