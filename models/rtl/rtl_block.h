// A Verilated generated block in the VP, behind the same register socket,
// AXI-Stream ports and interrupt line as its TLM model (models/accel).
#pragma once
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "models/accel/stream_block.h"
#include "models/common/interrupt_line.h"
#include "models/rtl/verilated_block.h"
#include "models/stream/axi_stream.h"

namespace stereovp {

/// @brief Runs a VerilatedBlock cycle by cycle at the instance's clock.
///
/// A bus access becomes an AXI4-Lite transaction on s_axi_control, clocked
/// through the RTL at once (its cycles run on the block's clock; the CPU sees
/// the interconnect's mmio_latency, as with the TLM model). Stream beats
/// cross as tvalid/tready handshakes: an input beat is offered from the edge
/// at which it has crossed its link, an output beat is handed to its link at
/// the edge it was taken, one beat per packet towards another RTL block (so
/// it sees it at the next edge, as through a register) and one image line
/// per packet towards anything else (a DMA writes a packet per burst). The
/// clock runs while a frame is under way (from the AP_START write to the last
/// output beat) and stops while the block is idle, so idle time costs no wall
/// time; the `interrupt` pin drives `irq` after every edge. Frame statistics
/// (report()) count the RTL's edges: ap_start, first input beat, last
/// output beat.
class RtlBlock : public sc_core::sc_module {
public:
    SC_HAS_PROCESS(RtlBlock);
    tlm_utils::simple_target_socket<RtlBlock> target_socket;  ///< s_axi_control
    InterruptLine irq;

    /// `spec` is the instance's TLM spec: its clock, ports and the timing and
    /// resource figures the report states beside the measured ones.
    RtlBlock(sc_core::sc_module_name name, std::unique_ptr<VerilatedBlock> rtl, const HlsBlockSpec& spec);

    /// Binds a catalog stream port; `beat_packets`: the other end is a cycle-driven RTL block.
    void connect(const std::string& port, AxiStreamChannel* channel, bool beat_packets);
    std::vector<std::string> port_names() const;
    nlohmann::json report() const;
    std::vector<std::string> activity() const;

private:
    struct InPort {
        const StreamPins* pins = nullptr;
        AxiStreamChannel* channel = nullptr;
        unsigned bytes = 1;
        StreamPacket packet;
        BeatTimes times;
        std::size_t next = 0;  // byte offset of the next beat in packet
        bool offered = false;
    };
    struct OutPort {
        const StreamPins* pins = nullptr;
        AxiStreamChannel* channel = nullptr;
        unsigned bytes = 1;
        bool beat_packets = false;
        StreamPacket chunk;            // beats taken, not yet handed to the link
        sc_core::sc_time first;        // when chunk's first beat was taken
        std::deque<std::pair<StreamPacket, sc_core::sc_time>> ready;  // handed over by edges, written by the thread
        uint64_t beats = 0;            // in this frame
    };
    // One AXI4-Lite access in flight: its phases as the RTL accepts them.
    struct Access {
        bool write = false;
        uint32_t addr = 0, data = 0, strb = 0xF;
        bool addr_done = false, data_done = false, done = false;
        uint32_t resp = 0, rdata = 0;
    };

    void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
    void thread();
    void edge();
    void drive_inputs(sc_core::sc_time now);
    void drive_axil();
    void sample_axil();
    void sample_outputs(sc_core::sc_time now, bool& all_out);
    void hand_over(OutPort& o);
    void on_write(uint32_t addr, uint32_t data);
    void start_frame(sc_core::sc_time now);
    void end_frame(sc_core::sc_time now);
    sc_core::sc_time edge_time(uint64_t c) const { return sc_core::sc_time::from_value(period_.value() * c); }
    bool busy() const { return running_ || start_pending_; }
    void catch_up();

    std::unique_ptr<VerilatedBlock> rtl_;
    StreamBlockParams params_;
    catalog::Resources resources_;
    sc_core::sc_time period_;
    std::vector<std::string> port_names_;
    std::vector<InPort> inputs_;
    std::vector<OutPort> outputs_;
    Access* access_ = nullptr;
    uint64_t cycle_ = 0;  // the next edge to run, counted from time 0
    sc_core::sc_event wake_;
    // What the bus wrote, seen as it goes to the RTL: the frame size and the
    // start/auto-restart bits (the RTL latches the same values at its start).
    uint32_t width_reg_ = 0, height_reg_ = 0;
    bool auto_restart_ = false, start_pending_ = false, running_ = false;
    unsigned width_ = 0, height_ = 0;
    sc_core::sc_time frame_start_, first_in_, first_out_;
    bool have_first_in_ = false, have_first_out_ = false;
    BlockFrameStats stats_;
    uint64_t edges_ = 0;  // edges run in all
};

}  // namespace stereovp
