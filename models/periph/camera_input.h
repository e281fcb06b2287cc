// A camera and its PL receiver: frames at a pixel clock with blanking into the
// cross-clock FIFO of its stream (gen/blocks/camera_input.yaml).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "models/common/register_bank.h"
#include "models/stream/axi_stream.h"
#include "models/stream/cdc_fifo.h"
#include "stereovp/model/camera_input.h"

namespace stereovp {

class TraceRecorder;

/// @brief Sends frames, one pixel per pixel-clock cycle of a line's active
/// part, while CTRL.ENABLE is set; its stream link is the cross-clock FIFO.
///
/// Frame n starts at enable + n x frame period (1 / frame_rate, or the raster
/// (width + h_blank) x (height + v_blank) clocks when frame_rate is 0); line y
/// of it at + y x (width + h_blank) clocks. Clearing ENABLE stops the camera
/// after the frame it is sending (in the blanking: at once). Frame n is image n mod count of `frames`.
/// What the FIFO loses is decided by CdcFifo when the reader asks for a line,
/// or when LOST, STATUS or the report is read (then up to the simulation's
/// time, which a core's access may be ahead of by its quantum).
class CameraInput : public sc_core::sc_module, public PulledSource {
public:
    SC_HAS_PROCESS(CameraInput);
    tlm_utils::simple_target_socket<CameraInput> target_socket;

    /// `images`: the frames, width x height bytes each, in order.
    CameraInput(sc_core::sc_module_name name, const model::camera_input::Params& params,
                std::vector<std::vector<uint8_t>> images);

    /// The stream the camera feeds (its depth is the FIFO's), read on a
    /// `read_hz` clock; null: the pixels go nowhere.
    void connect(AxiStreamChannel* channel, uint64_t read_hz);
    void set_trace(TraceRecorder* trace);

    bool pull(sc_core::sc_time asked, StreamPacket& packet, BeatTimes& times) override;
    nlohmann::json report();
    std::vector<std::string> activity() const;

    sc_core::sc_time line_period() const { return pixel_ * double(params_.width + params_.h_blank); }
    sc_core::sc_time frame_period() const;

private:
    void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
    unsigned transport_dbg(tlm::tlm_generic_payload& trans);
    void thread();
    void send_frame(uint64_t frame);
    void settle();
    void update_status();

    model::camera_input::Params params_;
    std::vector<std::vector<uint8_t>> images_;
    sc_core::sc_time pixel_;
    RegisterBank regs_;
    sc_core::sc_time access_delay_;
    AxiStreamChannel* channel_ = nullptr;
    std::unique_ptr<CdcFifo> fifo_;
    sc_core::sc_event enable_;
    bool enabled_ = false, running_ = false;
    uint64_t frames_sent_ = 0, pixels_sent_ = 0;
    uint64_t lost_flagged_ = 0;  // losses STATUS.OVERFLOW has been set for
    sc_core::sc_time first_frame_, last_frame_;
    TraceRecorder* trace_ = nullptr;
    unsigned trace_pid_ = 0, track_ = 0;
};

}  // namespace stereovp
