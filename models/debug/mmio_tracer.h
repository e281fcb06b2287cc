#pragma once
#include <cstdint>
#include <string>

#include "models/debug/register_map.h"
#include "models/debug/trace_file.h"

namespace stereovp {

/// @brief --trace-mmio: one line per register access on the bus:
/// time (us), master, R/W, address, size, value, component.register.
class MmioTracer {
public:
    MmioTracer(const std::string& path, const nlohmann::json& config);

    /// Ignores accesses outside the register windows (memory traffic).
    void record(uint64_t time_ps, const std::string& master, uint64_t address, unsigned size, uint64_t value,
                bool write, bool ok);
    /// Ends the trace (nothing is recorded after); throws on a write error.
    void close() { out_.close(); }

private:
    TraceFile out_;
    RegisterMap map_;
};

}  // namespace stereovp
