#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <systemc>

namespace stereovp {

/// @brief Collects a timeline in memory and writes it as Chrome trace-event
/// JSON (loads in ui.perfetto.dev and chrome://tracing).
///
/// One track (a "thread" of one process) per bus master, link, target and DMA
/// channel. Spans on one track never overlap because every track records a
/// party that serves one burst or transfer at a time.
class TraceRecorder {
public:
    /// A new named track; the returned id is used with span().
    unsigned add_track(const std::string& name);
    /// A span [start, start + duration) on `track`; `name` must be a string literal.
    void span(unsigned track, const char* name, sc_core::sc_time start, sc_core::sc_time duration, uint64_t bytes);
    /// Writes the JSON file; throws std::runtime_error if it cannot be written.
    void write(const std::string& path) const;
    std::size_t size() const { return spans_.size(); }

private:
    struct Span {
        unsigned track;
        const char* name;
        uint64_t start_ps;
        uint64_t duration_ps;
        uint64_t bytes;
    };
    std::vector<std::string> tracks_;
    std::vector<Span> spans_;
};

}  // namespace stereovp
