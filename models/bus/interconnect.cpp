// sc_spawn is only declared with dynamic processes enabled.
#define SC_INCLUDE_DYNAMIC_PROCESSES
#include "models/bus/interconnect.h"

#include <cinttypes>
#include <cstdio>
#include <stdexcept>

#include "models/bus/router.h"
#include "models/common/trace_recorder.h"

namespace stereovp {

sc_core::sc_time cycles_time(uint64_t cycles, uint64_t clock_hz) {
    // sc_time's default resolution is 1 ps; round to nearest. Exact below 1.8e7 cycles (a 4 KiB burst is <= 4096).
    return sc_core::sc_time::from_value((cycles * 1'000'000'000'000u + clock_hz / 2) / clock_hz);
}

namespace {
uint64_t beats(uint32_t bytes, unsigned width_bits) {
    const unsigned width = width_bits / 8;
    return (bytes + width - 1) / width;
}
}  // namespace

struct Interconnect::Port {
    std::string name;
    PortParams params;
    std::unique_ptr<BusResource> read;
    std::unique_ptr<BusResource> write;
};

struct Interconnect::Target {
    std::string region;
    std::string name;
    TargetParams params;
    std::unique_ptr<BusResource> resource;  // null when the bandwidth is unlimited
    std::vector<unsigned> requester_of_port;
};

Interconnect::Interconnect(const Router& router, sc_core::sc_time stats_window)
    : router_(router), window_(stats_window) {}

Interconnect::~Interconnect() = default;

BusResource::Served Interconnect::advance_burst() {
    return [](Burst* b) { b->master->advance(b); };
}

void Interconnect::add_port(const std::string& name, const PortParams& params) {
    auto port = std::make_unique<Port>();
    port->name = name;
    port->params = params;
    port->read = std::make_unique<BusResource>(name + ".read", Arbitration::round_robin, window_, advance_burst());
    port->write = std::make_unique<BusResource>(name + ".write", Arbitration::round_robin, window_, advance_burst());
    port->read->set_trace(trace_, name, "read");
    port->write->set_trace(trace_, name, "write");
    for (auto& t : targets_)
        if (t->resource) t->requester_of_port.push_back(t->resource->add_requester(name, params.priority));
    ports_.push_back(std::move(port));
}

void Interconnect::add_target(const std::string& region, const std::string& name, const TargetParams& params) {
    auto target = std::make_unique<Target>();
    target->region = region;
    target->name = name;
    target->params = params;
    if (params.bytes_per_second > 0) {
        target->resource = std::make_unique<BusResource>(name, params.arbitration, window_, advance_burst());
        target->resource->set_trace(trace_, name, "service");
        for (auto& p : ports_)
            target->requester_of_port.push_back(target->resource->add_requester(p->name, p->params.priority));
    }
    targets_.push_back(std::move(target));
}

void Interconnect::finish_trace() {
    for (auto& p : ports_) {
        p->read->finish_trace();
        p->write->finish_trace();
    }
    for (auto& t : targets_)
        if (t->resource) t->resource->finish_trace();
    for (auto& m : masters_) m->interface_.finish_trace();
}

BusMaster& Interconnect::add_master(const std::string& name, const std::string& port, const MasterParams& params) {
    for (unsigned i = 0; i < ports_.size(); ++i) {
        if (ports_[i]->name != port) continue;
        auto master = std::make_unique<BusMaster>(*this, name, i, params, window_);
        // Added to both directions together, so the index is the same on each.
        master->link_requester_ = ports_[i]->read->add_requester(name, 0);
        ports_[i]->write->add_requester(name, 0);
        masters_.push_back(std::move(master));
        return *masters_.back();
    }
    throw std::invalid_argument(name + ": no interconnect port named '" + port + "'");
}

const Interconnect::Target* Interconnect::target_for(uint64_t address) {
    const Router::Region* region = router_.decode(address);
    if (region == last_region_) return last_target_;
    last_region_ = region;
    last_target_ = nullptr;
    if (region)
        for (const auto& t : targets_)
            if (t->region == region->name) last_target_ = t.get();
    return last_target_;
}

void Interconnect::route(Burst& burst, const Port& port, uint64_t address) {
    BusResource* link = burst.write ? port.write.get() : port.read.get();
    const uint64_t cycles = port.params.address_cycles + beats(burst.bytes, port.params.data_width_bits);
    burst.path[burst.stages++] = {link, burst.master->link_requester_, cycles_time(cycles, port.params.clock_hz)};
    burst.latency = sc_core::SC_ZERO_TIME;
    const Target* target = target_for(address);
    if (!target) return;
    burst.latency = target->params.latency;
    if (!target->resource) return;
    const double ps = static_cast<double>(burst.bytes) * 1e12 / target->params.bytes_per_second;
    const unsigned port_index = burst.master->port_;
    burst.path[burst.stages++] = {target->resource.get(), target->requester_of_port[port_index],
                                  sc_core::sc_time::from_value(static_cast<uint64_t>(ps + 0.5))};
}

nlohmann::json Interconnect::report() const {
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    nlohmann::json masters = nlohmann::json::object(), links = nlohmann::json::object(),
                   targets = nlohmann::json::object();
    for (const auto& m : masters_) masters[m->name()] = m->report(now);
    for (const auto& p : ports_) {
        links[p->read->name()] = p->read->report(now);
        links[p->write->name()] = p->write->report(now);
    }
    for (const auto& t : targets_)
        if (t->resource) targets[t->name] = t->resource->report(now);
    return {{"elapsed_ps", now.value()}, {"window_ps", window_.value()},
            {"masters", masters}, {"links", links}, {"targets", targets}};
}

namespace {
void summary_row(std::string& out, const std::string& name, const TrafficStats& s, sc_core::sc_time elapsed) {
    if (s.transactions() == 0) return;
    const double seconds = elapsed.to_seconds();
    const double mbps = seconds > 0 ? static_cast<double>(s.bytes_read() + s.bytes_written()) / seconds / 1e6 : 0;
    char line[256];
    std::snprintf(line, sizeof line, "%-14s %12" PRIu64 " %12" PRIu64 " %9" PRIu64 " %6.1f %10.1f %11.1f %11.1f\n",
                  name.c_str(), s.bytes_read(), s.bytes_written(), s.transactions(),
                  seconds > 0 ? 100.0 * s.busy().to_seconds() / seconds : 0.0, mbps,
                  s.wait_mean().to_seconds() * 1e9, s.wait_max().to_seconds() * 1e9);
    out += line;
}
}  // namespace

std::string Interconnect::summary() const {
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    std::string out;
    for (const auto& m : masters_) summary_row(out, m->name(), m->stats(), now);
    if (out.empty()) return out;  // no bus traffic: no table
    for (const auto& p : ports_) {
        summary_row(out, p->read->name(), p->read->stats(), now);
        summary_row(out, p->write->name(), p->write->stats(), now);
    }
    for (const auto& t : targets_)
        if (t->resource) summary_row(out, t->name, t->resource->stats(), now);
    return "bus            bytes read  bytes written   bursts  busy%       MB/s  wait mean ns  wait max ns\n" + out;
}

// ---------------------------------------------------------------------------

BusMaster::BusMaster(Interconnect& bus, std::string name, unsigned port, const MasterParams& params,
                     sc_core::sc_time window)
    : bus_(bus),
      name_(std::move(name)),
      port_(port),
      params_(params),
      interface_(name_, Arbitration::round_robin, window, Interconnect::advance_burst()),
      slots_(params.outstanding),
      stats_(window) {
    if (params.outstanding == 0) throw std::invalid_argument(name_ + ": outstanding must be at least 1");
    interface_.add_requester(name_, 0);
    if (bus.trace()) {
        // Its slices go with the component it belongs to (the DMA "dma0" of master "dma0.mm2s").
        const auto dot = name_.find('.');
        const std::string owner = name_.substr(0, dot), channel = dot == std::string::npos ? "bus" : name_.substr(dot + 1);
        interface_.set_trace(bus.trace(), owner, channel + " AXI");
        trace_pid_ = bus.trace()->process(owner);
        outstanding_name_ = channel + " outstanding bursts";
    }
    for (auto& s : slots_) free_.push_back(&s);
    sc_core::sc_spawn_options options;
    options.spawn_method();
    options.set_sensitivity(&latency_event_);
    options.dont_initialize();
    sc_core::sc_spawn([this] { finish_due(); }, sc_core::sc_gen_unique_name(process_name("latency_" + name_).c_str()), &options);
}

sc_core::sc_time BusMaster::beats_time(uint32_t bytes) const {
    return cycles_time(beats(bytes, params_.data_width_bits), params_.clock_hz);
}

void BusMaster::issue(uint64_t tag, uint64_t address, uint32_t bytes, bool write) {
    if (free_.empty()) throw std::logic_error(name_ + ": burst issued with no free outstanding slot");
    Burst* b = free_.back();
    free_.pop_back();
    *b = Burst{};
    b->master = this;
    b->tag = tag;
    b->bytes = bytes;
    b->write = write;
    b->address = address;
    b->issued = sc_core::sc_time_stamp();
    b->path[b->stages++] = {&interface_, 0, beats_time(bytes)};
    bus_.route(*b, *bus_.ports_[port_], address);
    if (in_flight_++ == 0) busy_since_ = b->issued;
    if (bus_.trace()) bus_.trace()->counter(trace_pid_, outstanding_name_, b->issued, double(in_flight_));
    advance(b);
}

void BusMaster::advance(Burst* b) {
    // Queueing at its own interface is the master's own backlog, not contention: not counted as wait.
    if (b->next_stage == 1) b->wait = sc_core::SC_ZERO_TIME;
    if (b->next_stage < b->stages) {
        const Burst::Stage& s = b->path[b->next_stage++];
        s.resource->request(s.requester, b, s.service);
        return;
    }
    const uint64_t due = (sc_core::sc_time_stamp() + b->latency).value();
    latency_.push({{due, sequence_++}, b});
    latency_event_.notify(b->latency);  // an earlier pending notification wins, as wanted
}

void BusMaster::finish_due() {
    const uint64_t now = sc_core::sc_time_stamp().value();
    while (!latency_.empty() && latency_.top().first.first <= now) {
        Burst* b = latency_.top().second;
        latency_.pop();
        const sc_core::sc_time end = sc_core::sc_time_stamp();
        stats_.record(b->bytes, b->write, b->wait, end);
        stats_.record_latency(end - b->issued);
        if (--in_flight_ == 0) stats_.add_busy(end - busy_since_);
        if (bus_.trace()) bus_.trace()->counter(trace_pid_, outstanding_name_, end, double(in_flight_));
        const uint64_t tag = b->tag;
        free_.push_back(b);
        completed_event_.notify(sc_core::SC_ZERO_TIME);
        if (completion_) completion_(tag);
    }
    if (!latency_.empty()) latency_event_.notify(sc_core::sc_time::from_value(latency_.top().first.first - now));
}

nlohmann::json BusMaster::report(sc_core::sc_time elapsed) const {
    nlohmann::json out = stats_.to_json(elapsed);
    out["port"] = bus_.ports_[port_]->name;
    out["outstanding"] = params_.outstanding;
    return out;
}

}  // namespace stereovp
