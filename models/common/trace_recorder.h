#pragma once
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <map>
#include <string>

#include <systemc>

namespace stereovp {

/// @brief Writes a timeline as Chrome trace-event JSON while the simulation
/// runs (loads in ui.perfetto.dev and chrome://tracing), in bounded memory.
///
/// One process per subsystem (the CPU, each DMA, each block, each port, each
/// memory, the interrupt lines, the streams), tracks (threads) inside it,
/// complete-event slices with a category and arguments, and counters. Events
/// are written as they end, so the file is in completion order, which the
/// format allows; close() ends the JSON.
class TraceRecorder {
public:
    /// Opens `path` for writing; throws std::runtime_error if it cannot.
    explicit TraceRecorder(const std::string& path);
    ~TraceRecorder();
    TraceRecorder(const TraceRecorder&) = delete;
    TraceRecorder& operator=(const TraceRecorder&) = delete;

    /// The process of a subsystem, created on first use (same name, same pid).
    unsigned process(const std::string& name);
    /// A new track in a process; the id is used with span().
    unsigned track(unsigned pid, const std::string& name);

    struct Arg {
        const char* key;
        uint64_t value;
    };
    /// A slice [start, start + duration) on `track`; category and name are literals.
    void span(unsigned track, const char* category, const char* name, sc_core::sc_time start,
              sc_core::sc_time duration, std::initializer_list<Arg> args = {});
    /// A counter sample: `name` in process `pid` takes `value` from `at` on.
    void counter(unsigned pid, const std::string& name, sc_core::sc_time at, double value);

    /// Ends the JSON and closes the file; throws std::runtime_error on a write error.
    void close();
    const std::string& path() const { return path_; }
    uint64_t events() const { return events_; }

private:
    void begin_event();
    unsigned pid_of_track(unsigned track) const;

    std::string path_;
    std::FILE* file_ = nullptr;
    std::map<std::string, unsigned> processes_;
    std::map<unsigned, unsigned> track_pid_;  // tid -> pid
    unsigned next_tid_ = 1;
    uint64_t events_ = 0;
};

/// @brief Bytes per stats window as a rate counter: the window's value is
/// written when a later window starts, so memory stays one window's worth.
class RateCounter {
public:
    RateCounter(TraceRecorder* trace, unsigned pid, std::string name, sc_core::sc_time window)
        : trace_(trace), pid_(pid), name_(std::move(name)), window_(window) {}
    /// `bytes` that finished at `end` (non-decreasing times).
    void add(uint64_t bytes, sc_core::sc_time end);
    /// Writes the last window.
    void flush();

private:
    void emit(uint64_t window, double bytes);
    TraceRecorder* trace_;
    unsigned pid_;
    std::string name_;
    sc_core::sc_time window_;
    uint64_t current_ = 0;
    double bytes_ = 0;
    bool any_ = false;
};

}  // namespace stereovp
