#pragma once
#include <cstdint>
#include <deque>
#include <string>

#include <nlohmann/json.hpp>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "models/common/interrupt_line.h"
#include "models/common/register_bank.h"
#include "models/stream/axi_stream.h"
#include "stereovp/model/axi_dma.h"

namespace stereovp {

class BusMaster;
class TraceRecorder;

/// @brief Xilinx AXI DMA (PG021) in direct register mode.
///
/// MM2S reads [SA, SA+LENGTH) into its stream, one packet per burst, TLAST on
/// the last; S2MM writes stream packets to DA until TLAST and writes the
/// received byte count back to S2MM_LENGTH. Writing LENGTH (with RS set)
/// starts a channel with the address and length of that moment; writing
/// LENGTH or the address of a busy channel is no start and leaves the running
/// transfer as it was. Data moves through `initiator_socket` (the router, so
/// b_transport memcpy speed); time comes from the channel's BusMaster on the
/// interconnect, which keeps up to `outstanding` bursts in flight. Bursts are
/// at most max_burst beats and never cross a 4 KiB boundary (AXI rule).
/// LENGTH keeps its low `length_width` bits; a length of 0 starts nothing.
/// An error clears RS on both channels (the other halts at its next burst
/// boundary, without an error bit) and sets Err_Irq and the cause on the
/// failing one: DMAIntErr for an S2MM packet that does not fit the remaining
/// buffer (it is not written); DMADecErr when an address is not decoded (the
/// router's DECERR); DMASlvErr for any other error response. Offsets of the
/// 64 KiB window without a register read 0 and ignore writes (PG021).
class AxiDma : public sc_core::sc_module {
public:
    SC_HAS_PROCESS(AxiDma);
    tlm_utils::simple_target_socket<AxiDma> target_socket;        ///< AXI4-Lite registers
    tlm_utils::simple_initiator_socket<AxiDma> initiator_socket;  ///< data (M_AXI_MM2S and M_AXI_S2MM)
    InterruptLine mm2s_irq;
    InterruptLine s2mm_irq;

    AxiDma(sc_core::sc_module_name name, const model::axi_dma::Params& params, BusMaster& mm2s_bus, BusMaster& s2mm_bus);

    /// The stream MM2S writes into; unconnected, MM2S data is dropped (TREADY tied high).
    void connect_mm2s(AxiStreamChannel* stream) { mm2s_.stream = stream; }
    /// The stream S2MM reads from; unconnected, S2MM never receives anything.
    void connect_s2mm(AxiStreamChannel* stream) { s2mm_.stream = stream; }
    void set_trace(TraceRecorder* trace);

    /// Per-channel transfers, bytes and errors for report.json.
    nlohmann::json report() const;
    /// The channels blocked on their stream right now, and how far their transfer got.
    std::vector<std::string> activity() const;

private:
    struct Channel {
        Channel(const char* label_, bool s2mm_, uint32_t cr_, uint32_t sr_, uint32_t address_, uint32_t address_msb_,
                uint32_t length_, BusMaster* bus_, InterruptLine* irq_)
            : label(label_), s2mm(s2mm_), cr(cr_), sr(sr_), address(address_), address_msb(address_msb_),
              length(length_), bus(bus_), irq(irq_) {}
        const char* label;
        bool s2mm;
        uint32_t cr, sr, address, address_msb, length;  // register offsets
        BusMaster* bus;
        InterruptLine* irq;
        AxiStreamChannel* stream = nullptr;
        sc_core::sc_event start;
        sc_core::sc_event abort;
        bool busy = false;
        bool start_pending = false;  // set by LENGTH; the thread may still be leaving an aborted run
        sc_core::sc_time start_at;
        uint64_t generation = 0;  // bumped by a reset: running transfers give up
        sc_core::sc_time started;
        uint64_t transfers = 0;
        // Address and length as they were when LENGTH started the transfer: writes
        // while it runs are not a start (PG021) and must not change it either.
        uint64_t address_at_start = 0, length_at_start = 0;
        uint64_t transfer_bytes = 0;  // moved so far by the current transfer
        uint64_t bytes = 0;
        uint64_t errors = 0;
        unsigned track = 0;
        std::deque<std::pair<uint64_t, StreamPacket>> in_flight;  // MM2S: (tag, data) in issue order
        std::deque<uint64_t> done_tags;
        uint64_t next_tag = 0;
        bool on_stream = false;  // blocked in a read (S2MM) or write (MM2S) of its stream
    };
    enum class Response { ok, decode_error, slave_error };
    static uint32_t error_bit(Response r);

    void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
    unsigned transport_dbg(tlm::tlm_generic_payload& trans);
    void attach_channel_hooks(Channel& ch);
    void on_control_write(Channel& ch, uint32_t old);
    void on_length_write(Channel& ch);
    void halt_when_idle(Channel& ch);
    void reset_engine();
    void update_irq(Channel& ch);
    void finish(Channel& ch, uint32_t error_bit);
    bool running(const Channel& ch) const;

    // Transfers (axi_dma_transfer.cpp), each in its channel's thread.
    void mm2s_thread();
    void s2mm_thread();
    void wait_for_start(Channel& ch);
    void run_mm2s(uint64_t generation);
    void run_s2mm(uint64_t generation);
    uint32_t burst_bytes(uint64_t address, uint64_t remaining) const;
    bool wait_for_slot(Channel& ch, uint64_t generation);
    bool push_completed(Channel& ch, uint64_t generation);
    bool drain(Channel& ch, uint64_t generation);
    Response move_data(uint64_t address, uint8_t* data, uint32_t bytes, bool write);
    uint64_t channel_address(const Channel& ch) const;

    model::axi_dma::Params params_;
    RegisterBank regs_;
    Channel mm2s_;
    Channel s2mm_;
    sc_core::sc_time access_delay_;  // of the register access being served: when a start takes effect
    tlm::tlm_generic_payload data_trans_;
    TraceRecorder* trace_ = nullptr;
};

}  // namespace stereovp
