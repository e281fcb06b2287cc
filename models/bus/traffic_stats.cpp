#include "models/bus/traffic_stats.h"

#include <algorithm>

namespace stereovp {

void TrafficStats::record(uint32_t bytes, bool write, sc_core::sc_time wait, sc_core::sc_time end) {
    (write ? bytes_written_ : bytes_read_) += bytes;
    ++transactions_;
    wait_total_ += wait;
    wait_max_ = std::max(wait_max_, wait);
    const auto index = static_cast<std::size_t>(end.value() / window_.value());
    if (index >= window_bytes_.size()) window_bytes_.resize(index + 1, 0);
    window_bytes_[index] += bytes;
}

void TrafficStats::record_latency(sc_core::sc_time latency) {
    uint64_t ns = latency.value() / 1000;
    unsigned bucket = 0;
    while (ns > 1 && bucket + 1 < histogram_buckets) {
        ns >>= 1;
        ++bucket;
    }
    ++latency_ns_log2_[bucket];
    ++latency_samples_;
}

sc_core::sc_time TrafficStats::wait_mean() const {
    if (transactions_ == 0) return sc_core::SC_ZERO_TIME;
    return sc_core::sc_time::from_value(wait_total_.value() / transactions_);
}

nlohmann::json TrafficStats::to_json(sc_core::sc_time elapsed) const {
    const double window_s = window_.to_seconds();
    nlohmann::json bandwidth = nlohmann::json::array();
    for (uint64_t b : window_bytes_) bandwidth.push_back(static_cast<double>(b) / window_s);
    nlohmann::json out = {
        {"bytes_read", bytes_read_},
        {"bytes_written", bytes_written_},
        {"transactions", transactions_},
        {"busy_fraction", elapsed.value() ? busy_.to_seconds() / elapsed.to_seconds() : 0.0},
        {"wait_mean_ps", wait_mean().value()},
        {"wait_max_ps", wait_max_.value()},
        {"wait_total_ps", wait_total_.value()},
        {"bandwidth", {{"window_ps", window_.value()}, {"bytes_per_second", bandwidth}}},
    };
    if (latency_samples_) {
        nlohmann::json histogram = nlohmann::json::array();
        for (unsigned i = 0; i < histogram_buckets; ++i)
            if (latency_ns_log2_[i]) histogram.push_back({{"from_ns", i ? (uint64_t{1} << i) : 0}, {"count", latency_ns_log2_[i]}});
        out["latency_histogram"] = histogram;
    }
    return out;
}

}  // namespace stereovp
