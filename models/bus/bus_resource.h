#pragma once
#include <cstdint>
#include <deque>
#include <memory>
#include <functional>
#include <string>
#include <vector>

#include <systemc>

#include "models/common/trace_recorder.h"
#include "models/bus/traffic_stats.h"

namespace stereovp {

class TraceRecorder;
struct Burst;

/// `name` with the characters SystemC object names may not contain replaced.
std::string process_name(std::string name);

/// How a resource shared by several requesters picks the next burst.
enum class Arbitration { round_robin, priority };

/// @brief One server of the interconnect: a master's own AXI interface, one
/// direction of a port link, or a memory controller.
///
/// It serves one burst at a time for a service time the caller computes;
/// bursts that arrive while it is busy queue per requester and are granted by
/// round robin or by fixed priority (lower number first, round robin among
/// equals). The time a burst spends queued is its wait, i.e. its contention.
class BusResource {
public:
    /// Called when a burst's service ends (from a SystemC method: must not wait).
    using Served = std::function<void(Burst*)>;

    BusResource(std::string name, Arbitration policy, sc_core::sc_time stats_window, Served served);
    BusResource(const BusResource&) = delete;
    BusResource& operator=(const BusResource&) = delete;

    /// Adds a requester (a master on a link, a port at a target); returns its index.
    unsigned add_requester(const std::string& name, unsigned priority);
    void request(unsigned requester, Burst* burst, sc_core::sc_time service);
    /// Slices on track `track` of process `process`, and a bandwidth counter beside them.
    void set_trace(TraceRecorder* trace, const std::string& process, const std::string& track);
    /// Writes what the trace still holds (the last bandwidth window).
    void finish_trace();

    const std::string& name() const { return name_; }
    const TrafficStats& stats() const { return stats_; }
    /// Report section: totals plus wait per requester.
    nlohmann::json report(sc_core::sc_time elapsed) const;

private:
    struct Job {
        Burst* burst;
        sc_core::sc_time service;
        sc_core::sc_time arrival;
    };
    struct Requester {
        std::string name;
        unsigned priority;
        std::deque<Job> queue;
        sc_core::sc_time wait_total;
        sc_core::sc_time wait_max;
        uint64_t granted = 0;
    };
    unsigned pick() const;
    void grant_next();
    void on_service_end();

    std::string name_;
    Arbitration policy_;
    Served served_;
    std::vector<Requester> requesters_;
    unsigned waiting_ = 0;
    unsigned last_granted_ = 0;
    bool busy_ = false;
    Job current_{};
    sc_core::sc_time current_start_;
    sc_core::sc_event service_end_;
    TrafficStats stats_;
    TraceRecorder* trace_ = nullptr;
    unsigned track_ = 0;
    std::unique_ptr<RateCounter> rate_;
};

}  // namespace stereovp
