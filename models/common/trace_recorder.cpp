#include "models/common/trace_recorder.h"

#include <cerrno>
#include <cinttypes>
#include <cstring>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace stereovp {

namespace {

// Trace-event timestamps are microseconds; ps keep 6 decimals exactly.
void print_us(std::FILE* f, uint64_t ps) { std::fprintf(f, "%" PRIu64 ".%06" PRIu64, ps / 1000000, ps % 1000000); }

// Names go through the JSON library so that any character is escaped correctly.
std::string quoted(const std::string& s) { return nlohmann::json(s).dump(); }

}  // namespace

TraceRecorder::TraceRecorder(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "w")) {
    if (!file_) throw std::runtime_error(path + ": cannot open the trace file for writing");
    // A large buffer: the trace is written in big sequential chunks, not per event.
    std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);
    std::fputs("{\"displayTimeUnit\":\"ns\",\"traceEvents\":[\n", file_);
}

TraceRecorder::~TraceRecorder() {
    if (!file_) return;
    try {
        close();
    } catch (const std::exception&) {
        // A write error at exit cannot be reported any more; close() reports it when called.
    }
}

void TraceRecorder::begin_event() {
    if (events_++) std::fputs(",\n", file_);
}

unsigned TraceRecorder::process(const std::string& name) {
    auto it = processes_.find(name);
    if (it != processes_.end()) return it->second;
    const unsigned pid = static_cast<unsigned>(processes_.size() + 1);
    processes_[name] = pid;
    begin_event();
    std::fprintf(file_, "{\"ph\":\"M\",\"pid\":%u,\"name\":\"process_name\",\"args\":{\"name\":%s}}", pid,
                 quoted(name).c_str());
    begin_event();
    std::fprintf(file_, "{\"ph\":\"M\",\"pid\":%u,\"name\":\"process_sort_index\",\"args\":{\"sort_index\":%u}}", pid, pid);
    return pid;
}

unsigned TraceRecorder::track(unsigned pid, const std::string& name) {
    const unsigned tid = next_tid_++;  // tid 0 is avoided: some viewers treat it specially
    track_pid_[tid] = pid;
    begin_event();
    std::fprintf(file_, "{\"ph\":\"M\",\"pid\":%u,\"tid\":%u,\"name\":\"thread_name\",\"args\":{\"name\":%s}}", pid, tid,
                 quoted(name).c_str());
    begin_event();
    std::fprintf(file_, "{\"ph\":\"M\",\"pid\":%u,\"tid\":%u,\"name\":\"thread_sort_index\",\"args\":{\"sort_index\":%u}}",
                 pid, tid, tid);
    return tid;
}

unsigned TraceRecorder::pid_of_track(unsigned track) const {
    auto it = track_pid_.find(track);
    if (it == track_pid_.end()) throw std::logic_error("trace: span on an unknown track");
    return it->second;
}

void TraceRecorder::span(unsigned track, const char* category, const char* name, sc_core::sc_time start,
                         sc_core::sc_time duration, std::initializer_list<Arg> args) {
    if (!file_) return;
    begin_event();
    std::fprintf(file_, "{\"ph\":\"X\",\"cat\":\"%s\",\"pid\":%u,\"tid\":%u,\"name\":\"%s\",\"ts\":", category,
                 pid_of_track(track), track, name);
    print_us(file_, start.value());
    std::fputs(",\"dur\":", file_);
    print_us(file_, duration.value());
    std::fputs(",\"args\":{", file_);
    bool first = true;
    for (const Arg& a : args) {
        std::fprintf(file_, "%s\"%s\":%" PRIu64, first ? "" : ",", a.key, a.value);
        first = false;
    }
    std::fputs("}}", file_);
}

void TraceRecorder::counter(unsigned pid, const std::string& name, sc_core::sc_time at, double value) {
    if (!file_) return;
    begin_event();
    std::fprintf(file_, "{\"ph\":\"C\",\"pid\":%u,\"name\":%s,\"ts\":", pid, quoted(name).c_str());
    print_us(file_, at.value());
    std::fprintf(file_, ",\"args\":{\"value\":%.6g}}", value);
}

void TraceRecorder::close() {
    if (!file_) return;
    std::fputs("\n]}\n", file_);
    // fclose writes the last buffer: only its result tells whether the disk took it all.
    const bool written = std::fflush(file_) == 0 && !std::ferror(file_);
    const int error = errno;
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!written || !closed) throw std::runtime_error(path_ + ": write error: " + std::strerror(written ? errno : error));
}

void RateCounter::add(uint64_t bytes, sc_core::sc_time end) {
    if (!trace_) return;
    const uint64_t w = end.value() / window_.value();
    if (any_ && w != current_) {
        emit(current_, bytes_);
        // A gap of idle windows reads as zero from the window after the last busy one.
        if (w > current_ + 1) emit(current_ + 1, 0);
        bytes_ = 0;
    }
    current_ = w;
    bytes_ += double(bytes);
    any_ = true;
}

void RateCounter::flush() {
    if (!trace_ || !any_) return;
    emit(current_, bytes_);
    emit(current_ + 1, 0);
    any_ = false;
}

void RateCounter::emit(uint64_t window, double bytes) {
    trace_->counter(pid_, name_, sc_core::sc_time::from_value(window * window_.value()),
                    bytes / window_.to_seconds() / 1e6);
}

}  // namespace stereovp
