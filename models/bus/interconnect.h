#pragma once
#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <queue>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <systemc>

#include "models/bus/bus_resource.h"
#include "models/bus/traffic_stats.h"

namespace stereovp {

class BusMaster;
class Router;
class TraceRecorder;

/// An interconnect port (Zynq S_AXI_HPn_FPD): one link into the memory side.
struct PortParams {
    unsigned data_width_bits = 128;
    uint64_t clock_hz = 250'000'000;
    unsigned address_cycles = 1;  ///< address-phase cycles every burst spends on the link
    unsigned priority = 0;        ///< rank at a target with fixed-priority arbitration (0 = highest)
};

/// A memory-side target (DDR controller, on-chip RAM).
struct TargetParams {
    double bytes_per_second = 0;  ///< sustained bandwidth (peak x efficiency); 0 = unlimited
    sc_core::sc_time latency;     ///< access latency, pipelined: it delays a burst without occupying the target
    Arbitration arbitration = Arbitration::round_robin;
};

/// A bus master's own AXI interface (e.g. the DMA's M_AXI_MM2S).
struct MasterParams {
    unsigned data_width_bits = 64;
    uint64_t clock_hz = 250'000'000;
    unsigned outstanding = 4;  ///< bursts it keeps in flight
};

/// @brief One burst in flight through the interconnect.
struct Burst {
    struct Stage {
        BusResource* resource;
        unsigned requester;
        sc_core::sc_time service;
    };
    BusMaster* master = nullptr;
    uint64_t tag = 0;
    uint64_t address = 0;
    uint32_t bytes = 0;
    bool write = false;
    sc_core::sc_time issued;
    sc_core::sc_time wait;  ///< summed over the stages: this burst's contention
    std::array<Stage, 3> path{};
    unsigned stages = 0;
    unsigned next_stage = 0;
    sc_core::sc_time latency;  ///< after the last stage
};

/// @brief The timing side of the AXI interconnect: firmware never sees it.
///
/// A burst passes, store-and-forward, through its master's interface
/// (L beats at the master's width and clock), its port's read or write link
/// (address cycles + L beats at the port's width and clock; AXI read and
/// write channels are independent) and its target (bytes / bandwidth), then
/// the target's latency. With one burst outstanding a burst takes the sum of
/// these; with enough outstanding the slowest stage sets the throughput.
/// Links are shared round robin by the masters on a port; a target is shared
/// by the ports, round robin or by port priority as the target is configured.
class Interconnect {
public:
    Interconnect(const Router& router, sc_core::sc_time stats_window);
    ~Interconnect();
    Interconnect(const Interconnect&) = delete;
    Interconnect& operator=(const Interconnect&) = delete;

    void add_port(const std::string& name, const PortParams& params);
    /// `region` is the router's region name ("ddr.mem"); `name` is used in reports.
    void add_target(const std::string& region, const std::string& name, const TargetParams& params);
    BusMaster& add_master(const std::string& name, const std::string& port, const MasterParams& params);
    /// Records every resource's service spans; call before the first add_* (or never).
    void set_trace(TraceRecorder* trace) { trace_ = trace; }
    /// Writes what the trace still holds (the last bandwidth windows).
    void finish_trace();
    TraceRecorder* trace() const { return trace_; }

    /// `bus` section of report.json (keys in docs/REPORT.md).
    nlohmann::json report() const;
    /// Human summary table, one row per master, link and target that saw traffic; empty if none did.
    std::string summary() const;

private:
    friend class BusMaster;
    struct Port;
    struct Target;
    /// Fills the link and target stages of `burst` for `address`.
    void route(Burst& burst, const Port& port, uint64_t address);
    const Target* target_for(uint64_t address);
    static BusResource::Served advance_burst();

    const Router& router_;
    sc_core::sc_time window_;
    TraceRecorder* trace_ = nullptr;
    std::vector<std::unique_ptr<Port>> ports_;
    std::vector<std::unique_ptr<Target>> targets_;
    std::vector<std::unique_ptr<BusMaster>> masters_;
    const void* last_region_ = nullptr;
    const Target* last_target_ = nullptr;
};

/// @brief A master's handle on the interconnect: issue bursts, get completions.
class BusMaster {
public:
    /// Called (from a SystemC method, must not wait) when a burst has completed.
    using Completion = std::function<void(uint64_t tag)>;

    BusMaster(Interconnect& bus, std::string name, unsigned port, const MasterParams& params, sc_core::sc_time window);

    void on_complete(Completion completion) { completion_ = std::move(completion); }
    bool can_issue() const { return in_flight_ < params_.outstanding; }
    unsigned in_flight() const { return in_flight_; }
    /// Notified whenever a burst completes (a slot is free again).
    const sc_core::sc_event& completed_event() const { return completed_event_; }
    /// Starts a burst now; requires can_issue().
    void issue(uint64_t tag, uint64_t address, uint32_t bytes, bool write);

    const std::string& name() const { return name_; }
    const TrafficStats& stats() const { return stats_; }
    nlohmann::json report(sc_core::sc_time elapsed) const;

private:
    friend class Interconnect;
    void advance(Burst* burst);
    void finish_due();
    sc_core::sc_time beats_time(uint32_t bytes) const;

    Interconnect& bus_;
    std::string name_;
    unsigned port_;
    unsigned link_requester_ = 0;
    MasterParams params_;
    BusResource interface_;
    std::vector<Burst> slots_;
    std::vector<Burst*> free_;
    unsigned in_flight_ = 0;
    unsigned trace_pid_ = 0;  // the owning component's process in the trace
    std::string outstanding_name_;
    sc_core::sc_time busy_since_;
    // Bursts in their target's latency, earliest first (ties in issue order).
    using Due = std::pair<uint64_t, uint64_t>;  // (due time in ps, sequence)
    std::priority_queue<std::pair<Due, Burst*>, std::vector<std::pair<Due, Burst*>>, std::greater<>> latency_;
    uint64_t sequence_ = 0;
    sc_core::sc_event latency_event_;
    sc_core::sc_event completed_event_;
    Completion completion_;
    TrafficStats stats_;
};

/// Time of `cycles` clock cycles at `clock_hz`, rounded to the picosecond.
sc_core::sc_time cycles_time(uint64_t cycles, uint64_t clock_hz);

}  // namespace stereovp
