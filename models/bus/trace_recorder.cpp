#include "models/bus/trace_recorder.h"

#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace stereovp {

unsigned TraceRecorder::add_track(const std::string& name) {
    tracks_.push_back(name);
    return static_cast<unsigned>(tracks_.size());  // tid 0 is avoided: some viewers treat it specially
}

void TraceRecorder::span(unsigned track, const char* name, sc_core::sc_time start, sc_core::sc_time duration,
                         uint64_t bytes) {
    spans_.push_back({track, name, start.value(), duration.value(), bytes});
}

namespace {
// Trace-event timestamps are microseconds; ps keep 6 decimals exactly.
void print_us(std::FILE* f, uint64_t ps) { std::fprintf(f, "%" PRIu64 ".%06" PRIu64, ps / 1000000, ps % 1000000); }
}  // namespace

void TraceRecorder::write(const std::string& path) const {
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (!f) throw std::runtime_error(path + ": cannot open for writing: " + std::strerror(errno));
    std::fputs("{\"displayTimeUnit\":\"ns\",\"traceEvents\":[\n", f);
    std::fputs("{\"ph\":\"M\",\"pid\":1,\"name\":\"process_name\",\"args\":{\"name\":\"stereovp\"}}", f);
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
        // Names go through the JSON library so that any character is escaped correctly.
        const std::string quoted = nlohmann::json(tracks_[i]).dump();
        std::fprintf(f, ",\n{\"ph\":\"M\",\"pid\":1,\"tid\":%zu,\"name\":\"thread_name\",\"args\":{\"name\":%s}}", i + 1,
                     quoted.c_str());
        std::fprintf(f, ",\n{\"ph\":\"M\",\"pid\":1,\"tid\":%zu,\"name\":\"thread_sort_index\",\"args\":{\"sort_index\":%zu}}",
                     i + 1, i + 1);
    }
    for (const Span& s : spans_) {
        std::fprintf(f, ",\n{\"ph\":\"X\",\"pid\":1,\"tid\":%u,\"name\":\"%s\",\"ts\":", s.track, s.name);
        print_us(f, s.start_ps);
        std::fputs(",\"dur\":", f);
        print_us(f, s.duration_ps);
        std::fprintf(f, ",\"args\":{\"bytes\":%" PRIu64 "}}", s.bytes);
    }
    std::fputs("\n]}\n", f);
    // fclose writes the last buffer: only its result tells whether the disk took it all.
    const bool written = std::fflush(f) == 0 && !std::ferror(f);
    const int error = errno;
    if (std::fclose(f) != 0 || !written)
        throw std::runtime_error(path + ": write error: " + std::strerror(written ? errno : error));
}

}  // namespace stereovp
