#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>
#include <systemc>

namespace stereovp {

/// @brief Counters of one master, link or target of the interconnect.
///
/// Everything is per burst: bytes, transactions, the time a burst waited for
/// arbitration, the time the observed party was busy, bytes per window of
/// simulated time (attributed to the window in which the burst ended) and,
/// for masters, a log2 histogram of issue-to-completion latency.
class TrafficStats {
public:
    explicit TrafficStats(sc_core::sc_time window) : window_(window) {}

    void record(uint32_t bytes, bool write, sc_core::sc_time wait, sc_core::sc_time end);
    void record_latency(sc_core::sc_time latency);
    void add_busy(sc_core::sc_time t) { busy_ += t; }

    uint64_t bytes_read() const { return bytes_read_; }
    uint64_t bytes_written() const { return bytes_written_; }
    uint64_t transactions() const { return transactions_; }
    sc_core::sc_time busy() const { return busy_; }
    sc_core::sc_time wait_total() const { return wait_total_; }
    sc_core::sc_time wait_max() const { return wait_max_; }
    sc_core::sc_time wait_mean() const;
    sc_core::sc_time window() const { return window_; }

    /// Report section; `elapsed` is the simulated time the busy fraction is taken over.
    nlohmann::json to_json(sc_core::sc_time elapsed) const;

private:
    static constexpr unsigned histogram_buckets = 40;  // 1 ns .. 2^39 ns
    sc_core::sc_time window_;
    uint64_t bytes_read_ = 0;
    uint64_t bytes_written_ = 0;
    uint64_t transactions_ = 0;
    sc_core::sc_time busy_;
    sc_core::sc_time wait_total_;
    sc_core::sc_time wait_max_;
    std::vector<uint64_t> window_bytes_;
    std::array<uint64_t, histogram_buckets> latency_ns_log2_{};
    uint64_t latency_samples_ = 0;
};

}  // namespace stereovp
