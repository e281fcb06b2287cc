#include "models/periph/camera_input.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "models/common/register_access.h"
#include "models/common/trace_recorder.h"
#include "stereovp/regs/camera_input.h"

namespace stereovp {

using sc_core::sc_time;
using sc_core::sc_time_stamp;
namespace cam = regs::camera_input;

namespace {
sc_time period_of(uint64_t hz) { return sc_time::from_value(static_cast<uint64_t>(std::llround(1e12 / double(hz)))); }
}  // namespace

CameraInput::CameraInput(sc_core::sc_module_name name, const model::camera_input::Params& params,
                         std::vector<std::vector<uint8_t>> images)
    : sc_module(name),
      target_socket("target_socket"),
      params_(params),
      images_(std::move(images)),
      pixel_(period_of(params.clock)),
      regs_(this->name(), cam::registers, cam::reserved) {
    const std::size_t frame = std::size_t(params_.width) * std::size_t(params_.height);
    if (images_.empty()) throw std::invalid_argument(std::string(this->name()) + ": no frames");
    for (const auto& img : images_)
        if (img.size() != frame) throw std::invalid_argument(std::string(this->name()) + ": a frame is not width x height");
    target_socket.register_b_transport(this, &CameraInput::b_transport);
    target_socket.register_transport_dbg(this, &CameraInput::transport_dbg);
    regs_.set_instant_source([this] { return (sc_time_stamp() + access_delay_).value(); });
    regs_.set(cam::WIDTH::offset, unsigned(params_.width));
    regs_.set(cam::HEIGHT::offset, unsigned(params_.height));
    regs_.on_write(cam::CTRL::offset, [this](uint32_t, uint32_t, uint32_t) {
        enabled_ = regs_.get(cam::CTRL::offset) & cam::CTRL::ENABLE::mask;
        if (enabled_) enable_.notify(sc_core::SC_ZERO_TIME);
    });
    // The counters and the overflow flag show every pixel that arrived by the read.
    for (uint32_t r : {cam::STATUS::offset, cam::LOST::offset})
        regs_.on_read_view(r, [this](uint32_t) { settle(); });
    SC_THREAD(thread);
}

sc_time CameraInput::frame_period() const {
    const sc_time raster = line_period() * double(params_.height + params_.v_blank);
    if (params_.frame_rate <= 0) return raster;
    return std::max(raster, sc_time::from_value(static_cast<uint64_t>(std::llround(1e12 / params_.frame_rate))));
}

void CameraInput::connect(AxiStreamChannel* channel, uint64_t read_hz) {
    channel_ = channel;
    if (!channel_) return;
    CdcFifo::Timing t;
    t.write_period_ps = pixel_.value();
    t.read_period_ps = period_of(read_hz ? read_hz : channel_->clock_hz()).value();
    t.sync_stages = unsigned(params_.sync_stages);
    t.depth = channel_->capacity_bytes() / channel_->width_bytes();
    fifo_ = std::make_unique<CdcFifo>(t);
    fifo_->set_loss_hook([this](uint64_t at, uint64_t, uint64_t total) {
        if (trace_) trace_->counter(trace_pid_, "lost pixels", sc_time::from_value(at), double(total));
    });
    channel_->set_source(this);
}

void CameraInput::set_trace(TraceRecorder* trace) {
    trace_ = trace;
    if (!trace_) return;
    trace_pid_ = trace_->process(name());
    track_ = trace_->track(trace_pid_, "frames");
    trace_->counter(trace_pid_, "lost pixels", sc_time(), 0);
}

void CameraInput::b_transport(tlm::tlm_generic_payload& trans, sc_time& delay) {
    access_delay_ = delay;
    serve_register_access(regs_, trans);
    access_delay_ = sc_core::SC_ZERO_TIME;
}

unsigned CameraInput::transport_dbg(tlm::tlm_generic_payload& trans) { return serve_register_debug(regs_, trans); }

// Up to the simulation's time, not the bus access's: a core runs ahead of it by
// up to its quantum, and a block may still ask for a line before it catches up.
void CameraInput::settle() {
    if (!fifo_) return;
    fifo_->settle(sc_time_stamp().value());
    update_status();
}

// OVERFLOW is sticky for losses since the firmware last cleared it, not for every loss ever.
void CameraInput::update_status() {
    if (!fifo_) return;
    regs_.set(cam::LOST::offset, uint32_t(fifo_->lost()));
    if (fifo_->lost() > lost_flagged_) regs_.set_bits(cam::STATUS::offset, cam::STATUS::OVERFLOW::mask);
    lost_flagged_ = fifo_->lost();
}

void CameraInput::thread() {
    for (;;) {
        while (!enabled_) sc_core::wait(enable_);
        sc_time start = sc_time_stamp();
        while (enabled_) {
            if (sc_time_stamp() < start) sc_core::wait(start - sc_time_stamp());
            if (!enabled_) break;  // cleared in the blanking: no further frame
            send_frame(frames_sent_);
            start += frame_period();
        }
    }
}

void CameraInput::send_frame(uint64_t frame) {
    const sc_time start = sc_time_stamp();
    if (frames_sent_ == 0) first_frame_ = start;
    last_frame_ = start;
    running_ = true;
    regs_.set_bits(cam::STATUS::offset, cam::STATUS::RUNNING::mask);
    const auto& image = images_[frame % images_.size()];
    const std::size_t w = std::size_t(params_.width);
    for (std::size_t y = 0; y < std::size_t(params_.height); ++y) {
        const sc_time line = start + line_period() * double(y);
        if (sc_time_stamp() < line) sc_core::wait(line - sc_time_stamp());
        pixels_sent_ += w;
        if (!fifo_) continue;
        CdcFifo::Line l;
        l.pixels.assign(image.begin() + std::ptrdiff_t(y * w), image.begin() + std::ptrdiff_t((y + 1) * w));
        l.first_ps = line.value();
        l.user = y == 0;
        l.last = y + 1 == std::size_t(params_.height);
        fifo_->settle(line.value());
        update_status();
        fifo_->offer(std::move(l));
        channel_->source_ready();
    }
    const sc_time end = start + line_period() * double(params_.height - 1) + pixel_ * double(params_.width);
    if (sc_time_stamp() < end) sc_core::wait(end - sc_time_stamp());
    running_ = false;
    regs_.clear_bits(cam::STATUS::offset, cam::STATUS::RUNNING::mask);
    ++frames_sent_;
    regs_.set(cam::FRAMES::offset, uint32_t(frames_sent_));
    if (trace_) trace_->span(track_, "camera", "frame", start, end - start, {{"frame", frame}});
}

bool CameraInput::pull(sc_time asked, StreamPacket& packet, BeatTimes& times) {
    CdcFifo::Delivered d;
    if (!fifo_) return false;
    fifo_->set_read_pace(channel_->reader_pace().value());
    if (!fifo_->take(asked.value(), d)) return false;
    update_status();
    packet.data = std::move(d.pixels);
    packet.user = d.user;
    packet.last = d.last;
    // Beats spread evenly over (begin, arrival]: the first at first_visible.
    const uint64_t n = packet.data.size();
    const sc_time first = sc_time::from_value(d.first_visible_ps), last = sc_time::from_value(d.last_visible_ps);
    times.arrival = last;
    times.begin = n > 1 ? first - (last - first) / double(n - 1) : first - pixel_;
    return true;
}

nlohmann::json CameraInput::report() {
    settle();
    const double fps = params_.frame_rate > 0 ? params_.frame_rate : 1.0 / frame_period().to_seconds();
    nlohmann::json j = {{"pixel_clock_hz", params_.clock},
                        {"width", params_.width},
                        {"height", params_.height},
                        {"line_period_ps", line_period().value()},
                        {"frame_period_ps", frame_period().value()},
                        {"frame_rate", fps},
                        {"frames_sent", frames_sent_},
                        {"pixels_sent", pixels_sent_}};
    if (frames_sent_ > 1)
        j["sustained_fps"] = double(frames_sent_ - 1) / (last_frame_ - first_frame_).to_seconds();
    if (fifo_) {
        j["fifo"] = {{"depth", fifo_->depth()},
                     {"write_to_read_ps", fifo_->write_to_read_ps()},
                     {"read_to_write_ps", fifo_->read_to_write_ps()},
                     {"max_fill", fifo_->max_fill()},
                     {"pixels_kept", fifo_->kept()},
                     {"pixels_lost", fifo_->lost()}};
        if (fifo_->lost()) j["fifo"]["first_loss_ps"] = fifo_->first_loss_ps();
    }
    return j;
}

std::vector<std::string> CameraInput::activity() const {
    if (!running_) return {};
    return {"sending frame " + std::to_string(frames_sent_) + " (" + std::to_string(fifo_ ? fifo_->lost() : 0) +
            " pixels lost so far)"};
}

}  // namespace stereovp
