// A stereo pair of DVS sensors sending their recording as AER words, one
// stream per eye (gen/blocks/dvs_stereo.yaml, docs/EVENTS.md).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "models/common/register_bank.h"
#include "models/periph/dvs_scene.h"
#include "models/stream/axi_stream.h"

namespace stereovp {

class TraceRecorder;

/// @brief One eye's words in the order it sends them: its events, a TICK
/// after every `tick_us` of idle time (since its last word), END at
/// `duration_us` (after every event); due_us is when each is due after the enable.
struct DvsEyeWords {
    std::vector<std::uint64_t> words;
    std::vector<std::uint64_t> due_us;
};
DvsEyeWords dvs_eye_words(const kernels::aer::Recording& r, kernels::aer::Eye eye, std::uint64_t duration_us,
                          std::uint64_t tick_us);

/// @brief Sends the recording from CTRL.ENABLE: each word when its time stamp
/// is due (enable + t us), each eye on its own stream.
///
/// Words travel in packets (not one SystemC event per word): the words due
/// within one tick (100 us when tick is 0) of a packet's first, at most the
/// stream's depth, sent when the last is due with each beat's own time
/// (AxiStreamChannel::write_timed), so a reader sees the times it would see
/// word by word. The AER handshake is decided per packet: a packet that does
/// not fit its stream when due waits for room, and each of its events counts
/// as a stall (STALLS, the largest delay in the report); its time stamps stay
/// the sensor's (a late word enters when it can). ENABLE 0 sends the words due by then and END at once (waiting
/// only for room for END); a packet waiting for room then is not sent.
class DvsStereo : public sc_core::sc_module {
public:
    SC_HAS_PROCESS(DvsStereo);
    tlm_utils::simple_target_socket<DvsStereo> target_socket;

    DvsStereo(sc_core::sc_module_name name, const model::dvs_stereo::Params& params, DvsRecording recording);

    /// The eyes' streams; null: that eye's words go nowhere (counted all the same).
    void connect(AxiStreamChannel* left, AxiStreamChannel* right);
    void set_trace(TraceRecorder* trace);
    nlohmann::json report() const;
    std::vector<std::string> activity() const;

private:
    struct Side {
        const char* name;
        DvsEyeWords words;
        std::uint64_t event_words = 0;
        AxiStreamChannel* channel = nullptr;
        uint32_t count_reg = 0;
        // The current run (since the last enable).
        std::size_t next = 0;             ///< first word not sent
        std::size_t pending_end = 0;      ///< waiting for words [next, pending_end) to be due
        bool waiting = false;
        bool blocked = false;             ///< in the stream's write: waiting for room if time passes
        sc_core::sc_time blocked_since;
        std::uint64_t events = 0, ticks = 0, stalls = 0, packets = 0;
        sc_core::sc_time max_delay;
        bool ended = false;
        unsigned trace_counter = 0;
    };

    void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
    unsigned transport_dbg(tlm::tlm_generic_payload& trans);
    void left_thread() { run(sides_[0]); }
    void right_thread() { run(sides_[1]); }
    void run(Side& s);
    void send(Side& s);
    void end(Side& s);
    std::size_t packet_end(const Side& s) const;
    std::uint64_t events_by(const Side& s, sc_core::sc_time t) const;
    std::uint64_t stalls_by(const Side& s, sc_core::sc_time t) const;
    sc_core::sc_time due(const Side& s, std::size_t i) const;
    void update_status();
    bool stopped() const { return !enabled_ && sc_core::sc_time_stamp() >= stop_at_; }

    model::dvs_stereo::Params params_;
    DvsRecording rec_;
    Side sides_[2];
    RegisterBank regs_;
    sc_core::sc_time access_delay_;
    sc_core::sc_time start_;           ///< the enable of the current run
    sc_core::sc_time stop_at_;         ///< the disable that ends it
    std::uint64_t run_ = 0;           ///< enables so far
    std::uint64_t side_run_[2] = {0, 0};
    bool enabled_ = false;
    sc_core::sc_event enable_, stop_;
    TraceRecorder* trace_ = nullptr;
    unsigned trace_pid_ = 0;
};

}  // namespace stereovp
