#include "models/bus/router.h"

#include <stdexcept>

namespace stereovp {

Router::Router(sc_core::sc_module_name name) : sc_module(name) {}

Router::MasterSocket& Router::add_master(const std::string& name) {
    const int id = static_cast<int>(masters_.size());
    const std::string holder = std::string(this->basename()) + "_m_" + name;
    auto h = std::make_unique<SocketHolder<MasterSocket>>(sc_core::sc_gen_unique_name(holder.c_str()));
    h->socket.register_b_transport(this, &Router::b_transport, id);
    h->socket.register_transport_dbg(this, &Router::transport_dbg, id);
    h->socket.register_get_direct_mem_ptr(this, &Router::get_direct_mem_ptr, id);
    masters_.push_back(std::move(h));
    master_names_.push_back(name);
    return masters_.back()->socket;
}

Router::TargetSocket& Router::add_target(const std::string& name, uint64_t base, uint64_t size,
                                        sc_core::sc_time latency) {
    for (const auto& r : regions_)
        if (base < r.base + r.size && r.base < base + size)
            throw std::invalid_argument("region " + name + " overlaps " + r.name);
    const int id = static_cast<int>(targets_.size());
    std::string holder = std::string(this->basename()) + "_t_" + name;
    for (char& ch : holder)
        if (ch == '.') ch = '_';
    auto h = std::make_unique<SocketHolder<TargetSocket>>(sc_core::sc_gen_unique_name(holder.c_str()));
    h->socket.register_invalidate_direct_mem_ptr(this, &Router::invalidate_direct_mem_ptr, id);
    targets_.push_back(std::move(h));
    regions_.push_back({name, base, size, static_cast<unsigned>(id), latency});
    return targets_.back()->socket;
}

const Router::Region* Router::decode(uint64_t address) const {
    for (const auto& r : regions_)
        if (r.contains(address)) return &r;
    return nullptr;
}

const Router::Region* Router::route(tlm::tlm_generic_payload& trans) {
    const uint64_t a = trans.get_address();
    const Region* r = decode(a);
    if (!r || trans.get_data_length() > r->size - (a - r->base)) {
        trans.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return nullptr;
    }
    trans.set_address(a - r->base);
    return r;
}

void Router::b_transport(int master, tlm::tlm_generic_payload& trans, sc_core::sc_time& delay) {
    const uint64_t global = trans.get_address();
    const sc_core::sc_time start = sc_core::sc_time_stamp() + delay;
    if (const Region* r = route(trans)) {
        delay += r->latency;
        targets_[r->target]->socket->b_transport(trans, delay);
        trans.set_address(global);
    }
    if (observer_) observer_(master_names_[static_cast<std::size_t>(master)], trans, start);
}

unsigned Router::transport_dbg(int, tlm::tlm_generic_payload& trans) {
    const uint64_t global = trans.get_address();
    const Region* r = route(trans);
    if (!r) return 0;
    const unsigned n = targets_[r->target]->socket->transport_dbg(trans);
    trans.set_address(global);
    return n;
}

bool Router::get_direct_mem_ptr(int, tlm::tlm_generic_payload& trans, tlm::tlm_dmi& dmi) {
    const uint64_t global = trans.get_address();
    const Region* r = route(trans);
    if (!r) return false;
    const bool ok = targets_[r->target]->socket->get_direct_mem_ptr(trans, dmi);
    trans.set_address(global);
    if (ok) {
        dmi.set_start_address(dmi.get_start_address() + r->base);
        dmi.set_end_address(std::min<uint64_t>(dmi.get_end_address() + r->base, r->base + r->size - 1));
    }
    return ok;
}

void Router::invalidate_direct_mem_ptr(int target, sc_dt::uint64 start, sc_dt::uint64 end) {
    for (const auto& r : regions_) {
        if (r.target != static_cast<unsigned>(target)) continue;
        for (auto& m : masters_) m->socket->invalidate_direct_mem_ptr(start + r.base, end + r.base);
    }
}

}  // namespace stereovp
