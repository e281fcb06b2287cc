#pragma once
#include <functional>
#include <map>
#include <vector>
#include <memory>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>
#include <systemc>
#include <tlm>

#include "models/common/console.h"
#include "models/common/interrupt_line.h"

namespace stereovp {

class Router;
class Interconnect;
class AxiStreamChannel;

/// @brief What the builder hands every model factory: the resolved config,
/// the interconnect, interrupt wires by GIC ID and the console.
struct BuildContext {
    BuildContext(const nlohmann::json& cfg, Router& bus, Console& console, sc_core::sc_time mmio)
        : config(cfg), router(bus), uart_console(console), mmio_latency(mmio) {}

    const nlohmann::json& config;
    Router& router;
    Console& uart_console;
    sc_core::sc_time mmio_latency;
    /// The GIC's outputs into the core (nIRQ, nFIQ).
    InterruptLine cpu_irq;
    InterruptLine cpu_fiq;

    /// Wire for interrupt ID `id` (SPI or PPI number as the GIC counts it).
    InterruptLine& interrupt(unsigned id) { return interrupts[id]; }
    std::map<unsigned, InterruptLine> interrupts;
    /// Timing of the memory-side traffic (ports, DDR): masters and memories register here.
    Interconnect* interconnect = nullptr;
    /// The config's streams by endpoint ("dma0.m_axis_mm2s"); null for an unconnected port.
    AxiStreamChannel* stream(const std::string& endpoint) const {
        auto it = stream_ends.find(endpoint);
        return it == stream_ends.end() ? nullptr : it->second;
    }
    std::map<std::string, AxiStreamChannel*> stream_ends;
    /// Reports a run-time problem a model detects (stderr now, and report.json).
    std::function<void(const std::string&)> warn = [](const std::string&) {};
    /// An image file decoded to width x height 8-bit grey, resized as --load
    /// does (a camera's frames); throws ConfigEntryError("frames", why).
    std::function<std::vector<uint8_t>(const std::string& file, unsigned width, unsigned height)> load_frame;
    /// An image file decoded to 8-bit grey at its own size, returned in
    /// width and height (an event source's scene); throws InputError(why).
    std::function<std::vector<uint8_t>(const std::string& file, int& width, int& height)> decode_image;
    /// Timing only: blocks keep time, handshakes and traffic but compute no pixels.
    bool timing_only = false;
};

/// @brief A factory cannot build what a valid config entry asks for in this
/// build (e.g. `implementation: rtl` with no Verilated model of those
/// parameters): the builder reports it at the entry's location, exit status 2.
class ConfigEntryError : public std::invalid_argument {
public:
    /// `key` is the entry's key the message is about ("implementation").
    ConfigEntryError(std::string key, const std::string& message) : std::invalid_argument(message), key_(std::move(key)) {}
    const std::string& key() const { return key_; }

private:
    std::string key_;
};

/// @brief Anything a config's `components` entry instantiates.
///
/// The builder maps each of the component's address regions (named by the
/// catalog: "mem", "regs", "distributor", ...) onto the socket returned here.
class Component {
public:
    virtual ~Component() = default;
    virtual tlm::tlm_target_socket<32>* target(const std::string& region) = 0;
    /// Statistics for report.json under components.<name>.
    virtual void report(nlohmann::json&) const {}
    /// What the component is blocked on right now (empty: idle or not
    /// blocked), for the report of a run stopped while work was pending.
    virtual std::vector<std::string> activity() const { return {}; }
};

}  // namespace stereovp
