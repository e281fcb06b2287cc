// The memory types of the catalog (ddr4, sram) as config components.
#include "models/bus/interconnect.h"
#include "models/common/model_registry.h"
#include "models/mem/memory.h"
#include "stereovp/model/ddr4.h"
#include "stereovp/model/sram.h"

namespace stereovp {

namespace {

sc_core::sc_time picoseconds(uint64_t ps) { return sc_core::sc_time::from_value(ps); }

// DDR: a bandwidth (peak x efficiency) shared by the masters as configured.
TargetParams ddr4_timing(const model::ddr4::Params& p) {
    TargetParams t;
    t.latency = picoseconds(p.latency);
    t.bytes_per_second = double(p.transfer_rate) * double(p.data_width) / 8 * p.efficiency;
    t.arbitration = p.arbitration == "priority" ? Arbitration::priority : Arbitration::round_robin;
    return t;
}

// On-chip RAM: only a latency.
TargetParams sram_timing(const model::sram::Params& p) {
    TargetParams t;
    t.latency = picoseconds(p.latency);
    return t;
}

/// @brief A memory region of catalog type M, timed on the memory side of the interconnect.
template <typename M, TargetParams (*Timing)(const typename M::Params&)>
class MemoryComponent : public Component {
public:
    MemoryComponent(const nlohmann::json& cfg, BuildContext& ctx)
        : MemoryComponent(cfg.at("name").get<std::string>(), M::from_config(cfg), ctx) {}
    tlm::tlm_target_socket<32>* target(const std::string&) override { return &memory_.target_socket; }

private:
    MemoryComponent(const std::string& name, const typename M::Params& p, BuildContext& ctx)
        : memory_(name.c_str(), p.size, picoseconds(p.latency)) {
        ctx.interconnect->add_target(name + ".mem", name, Timing(p));
    }
    Memory memory_;
};

using Ddr4Component = MemoryComponent<model::ddr4::Model, ddr4_timing>;
using SramComponent = MemoryComponent<model::sram::Model, sram_timing>;

}  // namespace

STEREOVP_REGISTER_MODEL(ddr4, Ddr4Component);
STEREOVP_REGISTER_MODEL(sram, SramComponent);

}  // namespace stereovp
