// sc_spawn is only declared with dynamic processes enabled.
#define SC_INCLUDE_DYNAMIC_PROCESSES
#include "models/bus/bus_resource.h"

#include <algorithm>

#include "models/bus/interconnect.h"
#include "models/common/trace_recorder.h"

namespace stereovp {

std::string process_name(std::string name) {
    std::replace(name.begin(), name.end(), '.', '_');  // SystemC names may not contain '.'
    return name;
}

BusResource::BusResource(std::string name, Arbitration policy, sc_core::sc_time stats_window, Served served)
    : name_(std::move(name)), policy_(policy), served_(std::move(served)), stats_(stats_window) {
    sc_core::sc_spawn_options options;
    options.spawn_method();
    options.set_sensitivity(&service_end_);
    options.dont_initialize();
    sc_core::sc_spawn([this] { on_service_end(); }, sc_core::sc_gen_unique_name(process_name("bus_" + name_).c_str()), &options);
}

unsigned BusResource::add_requester(const std::string& name, unsigned priority) {
    requesters_.push_back({name, priority, {}, {}, {}, 0});
    return static_cast<unsigned>(requesters_.size() - 1);
}

void BusResource::set_trace(TraceRecorder* trace, const std::string& process, const std::string& track) {
    trace_ = trace;
    if (!trace_) return;
    const unsigned pid = trace_->process(process);
    track_ = trace_->track(pid, track);
    rate_ = std::make_unique<RateCounter>(trace_, pid, track + " MB/s", stats_.window());
}

void BusResource::finish_trace() {
    if (rate_) rate_->flush();
}

void BusResource::request(unsigned requester, Burst* burst, sc_core::sc_time service) {
    requesters_[requester].queue.push_back({burst, service, sc_core::sc_time_stamp()});
    ++waiting_;
    if (!busy_) grant_next();
}

// Scans from the requester after the last grant, so ties go round robin.
unsigned BusResource::pick() const {
    const auto n = static_cast<unsigned>(requesters_.size());
    unsigned best = n;
    for (unsigned k = 1; k <= n; ++k) {
        const unsigned r = (last_granted_ + k) % n;
        if (requesters_[r].queue.empty()) continue;
        if (policy_ == Arbitration::round_robin) return r;
        if (best == n || requesters_[r].priority < requesters_[best].priority) best = r;
    }
    return best;
}

void BusResource::grant_next() {
    const unsigned r = pick();
    Requester& req = requesters_[r];
    current_ = req.queue.front();
    req.queue.pop_front();
    --waiting_;
    last_granted_ = r;
    busy_ = true;
    current_start_ = sc_core::sc_time_stamp();
    const sc_core::sc_time wait = current_start_ - current_.arrival;
    current_.burst->wait += wait;
    current_.arrival = wait;  // kept for the statistics at the end of service
    req.wait_total += wait;
    req.wait_max = std::max(req.wait_max, wait);
    ++req.granted;
    service_end_.notify(current_.service);
}

void BusResource::on_service_end() {
    const Job done = current_;
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    stats_.record(done.burst->bytes, done.burst->write, done.arrival, now);
    stats_.add_busy(done.service);
    if (trace_) {
        trace_->span(track_, "bus", done.burst->write ? "write" : "read", current_start_, done.service,
                     {{"address", done.burst->address}, {"bytes", done.burst->bytes}, {"wait_ps", done.arrival.value()}});
        rate_->add(done.burst->bytes, now);
    }
    busy_ = false;
    // Grant the next burst before passing this one on, so the resource restarts at once.
    if (waiting_) grant_next();
    served_(done.burst);
}

nlohmann::json BusResource::report(sc_core::sc_time elapsed) const {
    nlohmann::json out = stats_.to_json(elapsed);
    out["arbitration"] = policy_ == Arbitration::round_robin ? "round_robin" : "priority";
    nlohmann::json per = nlohmann::json::object();
    for (const Requester& r : requesters_) {
        const uint64_t mean = r.granted ? r.wait_total.value() / r.granted : 0;
        per[r.name] = {{"transactions", r.granted}, {"wait_mean_ps", mean}, {"wait_max_ps", r.wait_max.value()},
                       {"priority", r.priority}};
    }
    out["requesters"] = per;
    return out;
}

}  // namespace stereovp
