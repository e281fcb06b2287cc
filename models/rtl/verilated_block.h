// A Verilated block seen through its pins: whatever its Verilated class
// (one per instance, its parameters compiled in), the RTL model drives it
// through this table, filled by the instance's generated adapter.
#pragma once
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace stereovp {

/// @brief One port of a Verilated model: its storage and width in bytes
/// (Verilator keeps a port of up to 64 bits in an integer of 1, 2, 4 or 8 bytes).
struct Pin {
    void* at = nullptr;
    unsigned bytes = 0;
    void set(uint64_t v) const { std::memcpy(at, &v, bytes); }
    uint64_t get() const {
        uint64_t v = 0;
        std::memcpy(&v, at, bytes);
        return v;
    }
};

/// @brief The AXI4-Stream pins of one catalog stream port.
struct StreamPins {
    std::string name;
    bool input = true;
    Pin tdata, tvalid, tready, tlast, tuser;
};

/// @brief The s_axi_control (AXI4-Lite) pins.
struct AxiLitePins {
    Pin awaddr, awvalid, awready, wdata, wstrb, wvalid, wready, bresp, bvalid, bready;
    Pin araddr, arvalid, arready, rdata, rresp, rvalid, rready;
};

/// @brief A Verilated block: clock, reset, interrupt, control port, streams.
class VerilatedBlock {
public:
    virtual ~VerilatedBlock() = default;
    /// Evaluates the model after its inputs changed.
    virtual void eval() = 0;

    Pin ap_clk, ap_rst_n, interrupt;
    AxiLitePins axil;
    std::vector<StreamPins> streams;  // catalog order
};

}  // namespace stereovp

/// A Pin of member NAME of Verilated model M (in an adapter).
#define STEREOVP_PIN(M, NAME) ::stereovp::Pin{&(M).NAME, unsigned(sizeof((M).NAME))}
