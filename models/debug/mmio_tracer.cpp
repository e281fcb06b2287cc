#include "models/debug/mmio_tracer.h"

#include <cinttypes>

namespace stereovp {

MmioTracer::MmioTracer(const std::string& path, const nlohmann::json& config) : out_(path), map_(config) {
    std::fprintf(out_.get(), "# time_us master rw address size value register\n");
}

void MmioTracer::record(uint64_t time_ps, const std::string& master, uint64_t address, unsigned size, uint64_t value,
                        bool write, bool ok) {
    if (!out_.get() || !map_.window_at(address)) return;
    std::fprintf(out_.get(), "%s %s %c 0x%08" PRIx64 " %u 0x%0*" PRIx64 " %s%s\n", format_us(time_ps).c_str(),
                 master.c_str(), write ? 'W' : 'R', address, size, static_cast<int>(size * 2), value,
                 map_.name(address).c_str(), ok ? "" : " ERROR");
}

}  // namespace stereovp
