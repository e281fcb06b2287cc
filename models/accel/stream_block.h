// Base of the streaming HLS blocks of the PL: ap_ctrl_hs control, AXI-Stream
// ports, clock/II/depth timing and per-block statistics.
#pragma once
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "models/common/catalog_model.h"
#include "models/common/interrupt_line.h"
#include "models/common/register_bank.h"
#include "models/stream/axi_stream.h"

namespace stereovp {

class TraceRecorder;

/// @brief Build-time parameters every streaming block has.
struct StreamBlockParams {
    uint64_t clock_hz = 100000000;  ///< the block's clock
    unsigned ii = 1;                ///< initiation interval: cycles per pixel
    unsigned window = 1;            ///< k of a k x k window block, 1 for row blocks
    unsigned depth = 0;             ///< pipeline depth in cycles (the instance's `latency`)
    unsigned max_width = 0;         ///< largest WIDTH the line buffers hold
    unsigned max_height = 0;
    /// Input an output pixel waits for beyond its own position: lag_rows lines
    /// and lag_pixels pixels (a centred k x k window: R = (k-1)/2 of each, the
    /// rows and columns below and right of the pixel, as the generated RTL's
    /// window generator and the kernels' line streams do).
    unsigned lag_rows = 0;
    unsigned lag_pixels = 0;
};

/// @brief Everything a StreamBlock takes from its catalog type and instance.
struct HlsBlockSpec {
    const RegisterSpec* registers = nullptr;  ///< the type's generated register table
    std::size_t register_count = 0;
    StreamBlockParams params;
    std::vector<catalog::StreamPort> ports;  ///< in catalog order; inputs and outputs keep it
    catalog::Resources resources;
};

/// The spec of an instance of catalog type M (a generated stereovp::model::<type>::Model).
template <typename M>
HlsBlockSpec hls_block_spec(const typename M::Params& p) {
    HlsBlockSpec s;
    s.registers = M::registers;
    s.register_count = M::register_count;
    s.params.clock_hz = p.clock;
    s.params.ii = unsigned(p.ii);
    s.params.window = unsigned(M::window_size(p));
    // Output pixel (x, y) of a centred window needs input (x + R, y + R), no more:
    // while row y + R streams in, the k-1 buffered rows hold rows y - R .. y + R - 1.
    s.params.lag_rows = (s.params.window - 1) / 2;
    s.params.lag_pixels = (s.params.window - 1) / 2;
    s.params.depth = unsigned(M::latency(p));
    s.params.max_width = unsigned(p.max_width);
    s.params.max_height = unsigned(p.max_height);
    s.ports = M::stream_ports(p);
    s.resources = M::resources(p);
    return s;
}

/// @brief What a streaming block measured, frame by frame (its report's figures).
struct BlockFrameStats {
    uint64_t frames = 0, rejected_starts = 0, writes_while_running = 0;
    uint64_t tlast_early = 0, tlast_missing = 0, lines_out = 0;
    sc_core::sc_time busy, stall_in, stall_out, first_latency, frame_time;
    sc_core::sc_time first_start, last_first_in, last_done;  // absolute: end-to-end figures
    struct Frame {
        sc_core::sc_time start, first_in, done;
    };
    std::vector<Frame> log;  // every completed frame (the pipeline report's measured rate)
    /// Appends a completed frame: ap_start, first input beat, ap_done.
    void add_frame(sc_core::sc_time start, sc_core::sc_time first_in, sc_core::sc_time done);
};

/// A block's report.json entry: its parameters, the size of its last frame
/// (0: the max size) and what it measured. The TLM and the RTL models share it,
/// so the pipeline report reads both alike.
nlohmann::json stream_block_report(const StreamBlockParams& params, const catalog::Resources& resources,
                                   const BlockFrameStats& stats, unsigned width, unsigned height, bool running,
                                   sc_core::sc_time period);

/// @brief A Vitis HLS streaming block with an ap_ctrl_hs s_axi_control port.
///
/// Control: writing CTRL.ap_start starts a frame; WIDTH, HEIGHT and the
/// block's own parameters are latched at that moment (as HLS samples scalar
/// arguments at ap_start), so a parameter written while running applies to the
/// next frame and is counted in the report (`writes_while_running`). ap_start
/// clears when the last input pixel is taken (ap_ready) unless auto_restart is
/// set; ap_done is set at the last output pixel and clears on read; ap_idle is
/// low while a frame runs. ISR bits are set by done/ready when enabled in IER
/// and toggle on write 1; the interrupt line is GIE && (ISR & IER).
/// A start with WIDTH or HEIGHT of 0 or above max_width/max_height, or with
/// parameters the block rejects, completes at once without touching the
/// streams (`rejected_starts`).
///
/// Timing, one image line per stream packet, in steps of W x II cycles: at
/// step s every input port takes its line s - offset (offset 0 unless the
/// block delays a port, as remap delays its maps), no earlier than W x II
/// cycles after step s-1 (data arriving later: input stall). With lag =
/// lag_rows x W + lag_pixels (a k x k window: R = (k-1)/2 rows and pixels),
/// output pixel p leaves at in(min(p + lag, last)) + depth cycles, paced at
/// II, so the first output comes lag + depth after the first input and a
/// frame takes W x H x II cycles plus that fill. An output line is written
/// when its last pixel would leave; a blocked write is output stall
/// (back-pressure).
/// Stream framing: TUSER on the first output line, TLAST on the last. An input
/// TLAST before the frame's last pixel (a short image) ends the input: the rest
/// of the frame is zeros (`tlast_early`); a frame whose last pixel came without
/// TLAST counts `tlast_missing` (excess data stays queued for the next frame).
/// One output line of every output port, due when its last pixel leaves the pipeline.
struct OutputLine {
    int index = 0;
    sc_core::sc_time ready;
    std::vector<std::vector<uint8_t>> data;  // per output port
};

class StreamBlock : public sc_core::sc_module {
public:
    SC_HAS_PROCESS(StreamBlock);
    tlm_utils::simple_target_socket<StreamBlock> target_socket;  ///< s_axi_control
    InterruptLine irq;                                           ///< interrupt (ap_done / ap_ready)

    /// Declares the spec's stream ports: inputs and outputs are numbered in catalog order.
    StreamBlock(sc_core::sc_module_name name, const HlsBlockSpec& spec);

    /// Binds a catalog stream port by name; unknown names throw.
    void connect(const std::string& port, AxiStreamChannel* channel);
    const std::vector<std::string>& port_names() const { return port_names_; }

    virtual ~StreamBlock() = default;
    virtual nlohmann::json report() const;
    /// What the block waits for now: a stream's data, room on a stream, or nothing.
    virtual std::vector<std::string> activity() const;
    /// Where refused starts and similar run-time problems are reported.
    void set_warning_sink(std::function<void(const std::string&)> warn) { warn_ = std::move(warn); }
    /// Frame spans on a track of its own in trace.json (null: no trace).
    void set_trace(TraceRecorder* trace);
    const StreamBlockParams& params() const { return params_; }
    sc_core::sc_time period() const { return period_; }
    /// Timing only (`stereovp run --timing-only`): frames keep their registers,
    /// handshakes, stream traffic and timing, but the kernel never runs and
    /// every output line is zeros, so a design point costs no pixel arithmetic.
    void set_timing_only(bool on) { timing_only_ = on; }

protected:
    RegisterBank& regs() { return regs_; }
    /// Registers whose writes while running are counted (beside WIDTH/HEIGHT).
    void watch_parameter(uint32_t offset);
    /// The lag of an output pixel behind the input (constructor only; the
    /// default follows the window, see StreamBlockParams).
    void set_lag(unsigned rows, unsigned pixels);
    /// Input port `port` (catalog order among the inputs) takes its line y at
    /// step y + lines; the frame then runs H + the largest delay steps.
    void delay_input(unsigned port, unsigned lines);

    /// Subclass hooks, called from the block's thread.
    virtual void latch_parameters() {}
    /// After latch_parameters(): false rejects the start (`rejected_starts`).
    virtual bool accept_parameters() { return true; }
    virtual void begin_frame(int width, int height) = 0;
    /// One step: per input port (catalog order) its line, or nullptr for a
    /// delayed port before its first line or after its last.
    virtual void process_line(const std::vector<const uint8_t*>& inputs) = 0;
    /// After the last input line: produce the remaining output lines.
    virtual void end_frame() = 0;

    /// One ap_start to ap_done. The default runs a frame of lines with the hooks
    /// above; a block whose work is not lines (spiking_stereo's events) runs its
    /// own, keeping this class's ap_ctrl_hs behaviour through the calls below.
    virtual void run() { run_frame(); }
    /// ap_start taken: running, ap_idle and ap_ready low.
    void begin_run();
    /// The last input is in: ap_ready (interrupt), ap_start cleared unless auto_restart.
    void input_done();
    /// ap_done and ap_idle (interrupt), not running.
    void end_run();
    /// A start refused (bad size or parameters): done at once, counted.
    void reject_start();
    /// A run-time problem for the run's warnings (none without a sink).
    void warn(const std::string& message) const {
        if (warn_) warn_(message);
    }
    const BlockFrameStats& frame_stats() const { return stats_; }
    bool running() const { return running_; }
    /// The stream bound to a catalog port (null: unconnected).
    AxiStreamChannel* channel_of(const std::string& port) const;
    /// Queues the next output line of output `port` (width x bytes_per_pixel bytes).
    void produce(unsigned port, const void* line);
    /// Block-specific entries of report() (e.g. a remap's window misses).
    virtual void report_extra(nlohmann::json&) const {}

private:
    struct Port {
        std::string name;
        unsigned bytes_per_pixel = 1;
        unsigned delay = 0;  // input: steps before its first line
        AxiStreamChannel* channel = nullptr;
        std::vector<uint8_t> carry;  // input: bytes of the last packet beyond the line
        bool carry_last = false;     // the carried bytes end with TLAST
        BeatTimes carry_times;       // when the carried packet's beats crossed the link
        std::size_t carry_base = 0;  // index of carry[0] in that packet
        std::deque<std::vector<uint8_t>> queued;  // output: produced, not yet sent
    };
    using Stats = BlockFrameStats;
    // What a thread of the block is blocked on, for activity().
    struct Blocked {
        const Port* port = nullptr;  // null: not blocked on a stream
        int line = 0;
    };

    void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
    unsigned transport_dbg(tlm::tlm_generic_payload& trans);
    void thread();
    void run_frame();
    void finish_frame();
    enum class LineEnd { none, tlast, short_line };  // how the packets of one line ended
    LineEnd read_line(Port& port, std::vector<uint8_t>& line, sc_core::sc_time& first);
    LineEnd assemble_line(Port& port, std::vector<uint8_t>& line, sc_core::sc_time& first, sc_core::sc_time& ready);
    void consume_line(int step, std::vector<std::vector<uint8_t>>& lines, std::vector<const uint8_t*>& ptrs);
    void produce_blank();
    void emit_ready(int y_done, bool tail);
    void output_thread();
    void write_line(OutputLine& line);
    sc_core::sc_time ready_time(int j) const;
    void on_ctrl_write(uint32_t old);
    void set_event(uint32_t isr_bit);
    void update_irq();

    StreamBlockParams params_;
    catalog::Resources resources_;
    RegisterBank regs_;
    sc_core::sc_time period_;
    sc_core::sc_time access_delay_;   ///< the annotated delay of the bus access being served
    std::vector<std::string> port_names_;
    std::vector<Port> inputs_, outputs_;
    sc_core::sc_event start_;
    bool running_ = false;
    bool input_ended_ = false;  // TLAST seen early in this frame
    bool saw_tlast_ = false;
    int width_ = 0, height_ = 0;
    int steps_ = 0;    // height_ + the largest input delay
    int emitted_ = 0;  // output lines handed to the output thread in this frame
    bool timing_only_ = false;
    int blanks_ = 0;  // timing only: zero lines queued on every output in this frame
    sc_core::sc_time frame_start_, first_in_;
    // Output lines computed but not yet out, with the time their last pixel
    // leaves the pipeline: the output thread writes them then, so a deep
    // pipeline does not hold up the input. At most pending_limit_ wait (the
    // pipeline's own storage); beyond that, back-pressure stalls the input.
    std::deque<OutputLine> pending_;
    std::size_t pending_limit_ = 2;
    sc_core::sc_event pending_pushed_, pending_popped_;
    std::vector<sc_core::sc_time> line_done_;  // when step y's lines were taken
    Stats stats_;
    TraceRecorder* trace_ = nullptr;
    unsigned track_ = 0;
    std::function<void(const std::string&)> warn_;
    bool warned_size_ = false;
    Blocked reading_, writing_;
    int current_line_ = 0;  // the input line being read
    bool waiting_room_ = false;
};

}  // namespace stereovp
