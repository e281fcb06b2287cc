#pragma once
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

namespace stereovp {

/// @brief Address decoder of the AXI interconnect, built from the config's map.
///
/// Masters and targets are attached by name: add_master() returns the socket
/// a master binds its initiator to, add_target() the socket to bind to a
/// target. Transactions reach targets with region-relative addresses; an
/// address outside every region gets TLM_ADDRESS_ERROR_RESPONSE (an AXI DECERR).
class Router : public sc_core::sc_module {
public:
    using MasterSocket = tlm_utils::simple_target_socket_tagged<Router>;
    using TargetSocket = tlm_utils::simple_initiator_socket_tagged<Router>;

    struct Region {
        std::string name;
        uint64_t base;
        uint64_t size;
        unsigned target;
        sc_core::sc_time latency;  ///< added to every access (the control path to register slaves)
        bool contains(uint64_t a) const { return a >= base && a - base < size; }
    };

    explicit Router(sc_core::sc_module_name name);

    MasterSocket& add_master(const std::string& name);
    TargetSocket& add_target(const std::string& name, uint64_t base, uint64_t size,
                             sc_core::sc_time latency = sc_core::SC_ZERO_TIME);

    /// Sees every b_transport after the target answered: the master's name,
    /// the transaction (global address, data, response) and the start time.
    using AccessObserver = std::function<void(const std::string& master, const tlm::tlm_generic_payload& trans,
                                              const sc_core::sc_time& start)>;
    void set_observer(AccessObserver observer) { observer_ = std::move(observer); }

    /// Region holding `address`, if any.
    const Region* decode(uint64_t address) const;
    const std::vector<Region>& regions() const { return regions_; }

private:
    void b_transport(int master, tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
    unsigned transport_dbg(int master, tlm::tlm_generic_payload& trans);
    bool get_direct_mem_ptr(int master, tlm::tlm_generic_payload& trans, tlm::tlm_dmi& dmi);
    void invalidate_direct_mem_ptr(int target, sc_dt::uint64 start, sc_dt::uint64 end);
    /// Rebases `trans` onto its region; nullptr (and DECERR) when it fits none.
    const Region* route(tlm::tlm_generic_payload& trans);

    // Sockets added after construction need a module of their own to live
    // in (SystemC only creates ports inside a module's constructor).
    template <typename Socket>
    struct SocketHolder : sc_core::sc_module {
        Socket socket;
        explicit SocketHolder(sc_core::sc_module_name n) : sc_module(n), socket("socket") {}
    };
    std::deque<std::unique_ptr<SocketHolder<MasterSocket>>> masters_;
    std::deque<std::unique_ptr<SocketHolder<TargetSocket>>> targets_;
    std::vector<Region> regions_;
    std::vector<std::string> master_names_;
    AccessObserver observer_;
};

}  // namespace stereovp
