#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>

#include "models/debug/symbolizer.h"
#include "models/debug/trace_file.h"

namespace stereovp {

/// @brief When --trace-insn records: from a start PC or time to a stop PC or
/// time; either end may be open. The stop instruction is the last recorded.
struct TraceWindow {
    std::optional<uint64_t> start_pc, stop_pc;
    std::optional<uint64_t> start_ps, stop_ps;
};

/// @brief --trace-insn: every executed instruction inside the window, as
/// time (us), PC, encoding and Capstone's disassembly, with a `function:`
/// line whenever execution enters another function.
class InsnTracer {
public:
    InsnTracer(const std::string& path, const Symbolizer* symbols, TraceWindow window);
    ~InsnTracer();
    InsnTracer(const InsnTracer&) = delete;
    InsnTracer& operator=(const InsnTracer&) = delete;

    void record(uint64_t time_ps, uint64_t pc, uint32_t encoding);
    /// True once the window has closed: nothing more will be recorded.
    bool finished() const { return state_ == State::done; }
    uint64_t recorded() const { return recorded_; }
    /// Ends the trace (nothing is recorded after); throws on a write error.
    void close() {
        state_ = State::done;
        out_.close();
    }

private:
    enum class State { waiting, tracing, done };
    const std::string& disassemble(uint64_t pc, uint32_t encoding);

    TraceFile out_;
    const Symbolizer* symbols_;
    TraceWindow window_;
    State state_;
    std::size_t capstone_ = 0;
    std::unordered_map<uint64_t, std::string> text_;  // PC -> disassembly (code does not change here)
    std::string function_;
    uint64_t recorded_ = 0;
};

}  // namespace stereovp
