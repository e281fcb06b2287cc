#pragma once
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/bus/interconnect.h"
#include "models/bus/router.h"
#include "models/common/trace_recorder.h"
#include "models/stream/axi_stream.h"
#include "models/common/console.h"
#include "models/cpu/arm_cpu.h"
#include "models/common/component.h"
#include "models/common/model_registry.h"

namespace stereovp {

/// @brief Options of one run that are not part of the SoC config.
struct PlatformOptions {
    std::string uart_out;  ///< file for UART output; empty = stdout
    std::string trace;     ///< Perfetto timeline written to this file while running; empty = none
    /// The firmware's argv (SYS_GET_CMDLINE): its path, then the arguments after `--`.
    std::vector<std::string> firmware_argv;
};

/// @brief The elaborated SoC: every component the config names, the
/// interconnect that decodes the config's address map, and the host CPU.
class Platform {
public:
    Platform(const nlohmann::json& config, const ModelRegistry& registry, ElfImage firmware,
             const PlatformOptions& options);
    /// Every component but no CPU: `bus_master` takes the core's place on the
    /// bus (benches and the register-space fuzzer drive the SoC from it).
    /// cpu() must not be called on such a platform.
    Platform(const nlohmann::json& config, const ModelRegistry& registry, const PlatformOptions& options,
             tlm::tlm_initiator_socket<32>& bus_master);
    ~Platform();

    ArmCpu& cpu() { return *cpu_; }
    /// Where the UART writes (stdout or --uart-out).
    Console& uart_console() { return *console_; }
    const nlohmann::json& config() const { return config_; }
    /// Per-component statistics, keyed by instance name.
    nlohmann::json component_reports() const;
    /// Interconnect statistics (`bus` in report.json, docs/REPORT.md) and stream counters.
    nlohmann::json bus_report() const;
    nlohmann::json stream_reports() const;
    /// Warnings the models raised during the run, in order.
    const std::vector<std::string>& warnings() const { return warnings_; }
    /// What each component is blocked on now: "name: ..." lines (empty: nothing pending).
    std::vector<std::string> blocked() const;
    /// Human summary table of the bus traffic (empty when there was none).
    std::string bus_summary() const;
    /// Copies [address, address+length) to (write) or from a memory component
    /// through its debug transport (no simulated time); throws InputError when
    /// the range is not inside one memory region. Usable before and after the run.
    void debug_access(uint64_t address, uint8_t* data, uint64_t length, bool write);
    /// Ends the timeline (options.trace): the slices still open, the last
    /// counter windows, the closing of the JSON; throws on a write error.
    void finish_trace();

private:
    void build(const ModelRegistry& registry, const PlatformOptions& options);
    void build_components(const ModelRegistry& registry);
    void build_interconnect();
    void build_streams();
    std::vector<AddressWindow> address_map() const;
    void trace_interrupts();

    nlohmann::json config_;
    std::unique_ptr<Console> console_;
    std::unique_ptr<Router> router_;
    std::unique_ptr<BuildContext> context_;
    std::unique_ptr<TraceRecorder> trace_;
    std::unique_ptr<Interconnect> interconnect_;
    std::deque<AxiStreamChannel> streams_;
    std::vector<std::pair<std::string, std::unique_ptr<Component>>> components_;
    std::unique_ptr<ArmCpu> cpu_;
    std::vector<std::string> warnings_;
};

}  // namespace stereovp
