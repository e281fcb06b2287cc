#include "models/accel/stream_block.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "models/bus/trace_recorder.h"
#include "models/common/register_access.h"
#include "stereovp/regs/hls_control.h"

namespace stereovp {

using sc_core::sc_time;
using sc_core::sc_time_stamp;
namespace hc = regs::hls_control;

StreamBlock::StreamBlock(sc_core::sc_module_name name, const HlsBlockSpec& spec)
    : sc_module(name),
      target_socket("target_socket"),
      params_(spec.params),
      resources_(spec.resources),
      regs_(this->name(), spec.registers, spec.register_count),
      period_(sc_time::from_value(static_cast<uint64_t>(std::llround(1e12 / double(params_.clock_hz))))) {
    if (params_.ii == 0 || params_.window % 2 == 0)
        throw std::invalid_argument(std::string(this->name()) + ": ii must be >= 1 and the window odd");
    for (const catalog::StreamPort& s : spec.ports) {
        if (s.width % 8) throw std::invalid_argument(std::string(this->name()) + ": stream " + s.name + " is not whole bytes");
        Port port;
        port.name = s.name;
        port.bytes_per_pixel = s.bytes();
        (s.dir == catalog::PortDir::in ? inputs_ : outputs_).push_back(std::move(port));
        port_names_.push_back(s.name);
    }
    target_socket.register_b_transport(this, &StreamBlock::b_transport);
    regs_.on_write(hc::CTRL::offset, [this](uint32_t, uint32_t old, uint32_t) { on_ctrl_write(old); });
    for (uint32_t r : {hc::GIE::offset, hc::IER::offset, hc::ISR::offset})
        regs_.on_write(r, [this](uint32_t, uint32_t, uint32_t) { update_irq(); });
    watch_parameter(hc::WIDTH::offset);
    watch_parameter(hc::HEIGHT::offset);
    SC_THREAD(thread);
    SC_THREAD(output_thread);
}

void StreamBlock::set_trace(TraceRecorder* trace) {
    trace_ = trace;
    if (trace_) track_ = trace_->add_track(std::string(name()) + " (HLS block)");
}

void StreamBlock::watch_parameter(uint32_t offset) {
    regs_.on_write(offset, [this](uint32_t, uint32_t, uint32_t) {
        if (running_) ++stats_.writes_while_running;
    });
}

void StreamBlock::connect(const std::string& port, AxiStreamChannel* channel) {
    for (auto* ports : {&inputs_, &outputs_})
        for (Port& p : *ports)
            if (p.name == port) {
                p.channel = channel;
                return;
            }
    throw std::invalid_argument(std::string(name()) + ": no stream port '" + port + "'");
}

void StreamBlock::b_transport(tlm::tlm_generic_payload& trans, sc_time&) { serve_register_access(regs_, trans); }

void StreamBlock::on_ctrl_write(uint32_t old) {
    const bool start = regs_.get(hc::CTRL::offset) & hc::CTRL::AP_START::mask;
    if (start && !(old & hc::CTRL::AP_START::mask) && !running_) start_.notify(sc_core::SC_ZERO_TIME);
}

void StreamBlock::set_event(uint32_t isr_bit) {
    if (regs_.get(hc::IER::offset) & isr_bit) regs_.set_bits(hc::ISR::offset, isr_bit);
    update_irq();
}

void StreamBlock::update_irq() {
    const bool enabled = regs_.get(hc::GIE::offset) & hc::GIE::ENABLE::mask;
    irq.set(enabled && (regs_.get(hc::ISR::offset) & regs_.get(hc::IER::offset)) != 0);
}

void StreamBlock::thread() {
    for (;;) {
        while (!(regs_.get(hc::CTRL::offset) & hc::CTRL::AP_START::mask)) sc_core::wait(start_);
        run_frame();
    }
}

void StreamBlock::run_frame() {
    running_ = true;
    frame_start_ = sc_time_stamp();
    width_ = static_cast<int>(regs_.get(hc::WIDTH::offset));
    height_ = static_cast<int>(regs_.get(hc::HEIGHT::offset));
    latch_parameters();
    regs_.clear_bits(hc::CTRL::offset, hc::CTRL::AP_IDLE::mask | hc::CTRL::AP_READY::mask);
    const bool bad_size = width_ == 0 || height_ == 0 || unsigned(width_) > params_.max_width ||
                          unsigned(height_) > params_.max_height;
    if (bad_size) {
        // Nothing to stream; clearing ap_start even with auto_restart keeps it from spinning.
        ++stats_.rejected_starts;
        regs_.clear_bits(hc::CTRL::offset, hc::CTRL::AP_START::mask);
        regs_.set_bits(hc::CTRL::offset, hc::CTRL::AP_READY::mask | hc::CTRL::AP_DONE::mask | hc::CTRL::AP_IDLE::mask);
        set_event(hc::ISR::AP_READY::mask | hc::ISR::AP_DONE::mask);
        running_ = false;
        return;
    }
    begin_frame(width_, height_);
    // Lines whose pixels are still in the pipeline: its depth plus the window's
    // look-ahead into the next row, in lines, and the line being written.
    const uint64_t row_cycles = uint64_t(width_) * params_.ii;
    pending_limit_ = std::size_t((params_.depth + (params_.window / 2) * params_.ii) / row_cycles) + 2;
    line_done_.assign(static_cast<std::size_t>(height_), sc_time());
    emitted_ = 0;
    saw_tlast_ = false;
    input_ended_ = false;
    std::vector<std::vector<uint8_t>> lines(inputs_.size());
    std::vector<const uint8_t*> ptrs(inputs_.size());
    for (int y = 0; y < height_; ++y) {
        consume_line(y, lines);
        for (std::size_t i = 0; i < lines.size(); ++i) ptrs[i] = lines[i].data();
        process_line(ptrs);
        emit_ready(y, false);
    }
    // ap_ready: the last input pixel is in; HLS clears ap_start here unless auto_restart.
    if (!(regs_.get(hc::CTRL::offset) & hc::CTRL::AUTO_RESTART::mask)) regs_.clear_bits(hc::CTRL::offset, hc::CTRL::AP_START::mask);
    regs_.set_bits(hc::CTRL::offset, hc::CTRL::AP_READY::mask);
    set_event(hc::ISR::AP_READY::mask);
    if (!inputs_.empty() && inputs_[0].channel && !saw_tlast_ && !input_ended_) ++stats_.tlast_missing;
    end_frame();
    emit_ready(height_ - 1, true);
    while (!pending_.empty()) sc_core::wait(pending_popped_);  // ap_done: the last pixel is out
    finish_frame();
}

// ap_done, statistics and the frame's trace spans.
void StreamBlock::finish_frame() {
    regs_.set_bits(hc::CTRL::offset, hc::CTRL::AP_DONE::mask | hc::CTRL::AP_IDLE::mask);
    set_event(hc::ISR::AP_DONE::mask);
    if (trace_) {
        // Started before its data arrived (the firmware starts blocks first): show the wait apart.
        if (first_in_ > frame_start_) trace_->span(track_, "wait for input", frame_start_, first_in_ - frame_start_, 0);
        trace_->span(track_, "frame", first_in_, sc_time_stamp() - first_in_,
                     uint64_t(width_) * uint64_t(height_) * (outputs_.empty() ? 0 : outputs_[0].bytes_per_pixel));
    }
    if (stats_.frames == 0) stats_.first_start = frame_start_;
    ++stats_.frames;
    stats_.last_first_in = first_in_;
    stats_.last_done = sc_time_stamp();
    stats_.frame_time = sc_time_stamp() - frame_start_;
    stats_.busy += stats_.frame_time;
    running_ = false;
}

// Fills `line` with one image line of the port, reassembled from packets of any size.
StreamBlock::LineEnd StreamBlock::read_line(Port& port, std::vector<uint8_t>& line) {
    const std::size_t need = static_cast<std::size_t>(width_) * port.bytes_per_pixel;
    line.resize(need);
    if (!port.channel || input_ended_) {
        std::fill(line.begin(), line.end(), 0);
        return LineEnd::none;
    }
    // A short line (TLAST before its end) reads as zeros from there on.
    auto ended = [&](std::size_t have) {
        std::fill(line.begin() + static_cast<std::ptrdiff_t>(have), line.end(), 0);
        return have == need ? LineEnd::tlast : LineEnd::short_line;
    };
    // TLAST marks the packet's last byte, which may lie beyond this line (in carry).
    std::size_t have = std::min(need, port.carry.size());
    std::memcpy(line.data(), port.carry.data(), have);
    port.carry.erase(port.carry.begin(), port.carry.begin() + static_cast<std::ptrdiff_t>(have));
    if (have > 0 && port.carry.empty() && port.carry_last) {
        port.carry_last = false;
        return ended(have);
    }
    while (have < need) {
        StreamPacket p;
        port.channel->read(p);
        if (have == 0 && p.data.size() == need) {
            // A whole line in one packet (block to block): take its buffer instead of copying.
            line.swap(p.data);
            port.carry.clear();
            return p.last ? LineEnd::tlast : LineEnd::none;
        }
        const std::size_t n = std::min(need - have, p.data.size());
        std::memcpy(line.data() + have, p.data.data(), n);
        port.carry.assign(p.data.begin() + static_cast<std::ptrdiff_t>(n), p.data.end());
        have += n;
        if (!p.last) continue;
        if (!port.carry.empty()) {
            port.carry_last = true;
            return LineEnd::none;
        }
        return ended(have);
    }
    return LineEnd::none;
}

void StreamBlock::consume_line(int y, std::vector<std::vector<uint8_t>>& lines) {
    const bool final_line = y == height_ - 1;
    const sc_time asked = sc_time_stamp();  // after any wait for room in the pipeline: back-pressure, not input stall
    bool early = false;
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
        Port& port = inputs_[i];
        const LineEnd end = read_line(port, lines[i]);
        if (end == LineEnd::none) continue;
        if (end == LineEnd::tlast && final_line) saw_tlast_ = true;
        else early = true;
    }
    if (early && !input_ended_) {
        input_ended_ = true;  // a short image: the rest of the frame is zeros
        ++stats_.tlast_early;
    }
    const sc_time pace = period_ * double(uint64_t(width_) * params_.ii);
    const sc_time target = (y == 0 ? frame_start_ : line_done_[y - 1]) + pace;
    const sc_time now = sc_time_stamp();
    if (now < target) sc_core::wait(target - now);
    else stats_.stall_in += now - std::max(target, asked);
    line_done_[y] = sc_time_stamp();
    if (y == 0) {
        const sc_time first = period_ * double(uint64_t(width_ - 1) * params_.ii);
        first_in_ = std::max(frame_start_, line_done_[0] > first ? line_done_[0] - first : sc_time());
    }
}

// When the last pixel of output line j leaves: in(min(p + lag, last)) + depth.
sc_time StreamBlock::ready_time(int j) const {
    const int64_t k = params_.window, w = width_;
    const int64_t lag = (k - 1) * w + (k - 1) / 2;
    const int64_t y_in = std::min<int64_t>(j + k - 1, height_ - 1);
    const int64_t pixels = (j + 1) * w + lag - (y_in + 1) * w;
    return line_done_[static_cast<std::size_t>(y_in)] + period_ * double(params_.depth) +
           period_ * double(uint64_t(pixels) * params_.ii);
}

void StreamBlock::emit_ready(int y_done, bool tail) {
    const int k = static_cast<int>(params_.window);
    while (emitted_ < height_ && (tail || emitted_ + k - 1 <= y_done)) {
        bool have = true;
        for (const Port& p : outputs_) have = have && !p.queued.empty();
        if (!have) break;
        // The pipeline is full of lines the output cannot take: the input waits.
        while (pending_.size() >= pending_limit_) sc_core::wait(pending_popped_);
        OutputLine line;
        line.index = emitted_;
        line.ready = ready_time(emitted_);
        for (Port& p : outputs_) {
            line.data.push_back(std::move(p.queued.front()));
            p.queued.pop_front();
        }
        pending_.push_back(std::move(line));
        pending_pushed_.notify(sc_core::SC_ZERO_TIME);
        ++emitted_;
    }
}

void StreamBlock::output_thread() {
    for (;;) {
        while (pending_.empty()) sc_core::wait(pending_pushed_);
        write_line(pending_.front());
        pending_.pop_front();
        pending_popped_.notify(sc_core::SC_ZERO_TIME);
    }
}

void StreamBlock::write_line(OutputLine& line) {
    if (sc_time_stamp() < line.ready) sc_core::wait(line.ready - sc_time_stamp());
    if (line.index == 0) {
        const sc_time row = period_ * double(uint64_t(width_ - 1) * params_.ii);
        const sc_time first_out = line.ready > row ? line.ready - row : sc_time();
        stats_.first_latency = first_out > first_in_ ? first_out - first_in_ : sc_time();
    }
    for (std::size_t i = 0; i < outputs_.size(); ++i) {
        Port& p = outputs_[i];
        StreamPacket packet;
        packet.data = std::move(line.data[i]);
        packet.user = line.index == 0;
        packet.last = line.index == height_ - 1;
        if (!p.channel) continue;  // unconnected output: TREADY tied high
        const sc_time start = sc_time_stamp();
        p.channel->write(std::move(packet));
        stats_.stall_out += sc_time_stamp() - start;
    }
    ++stats_.lines_out;
}

void StreamBlock::produce(unsigned port, const void* line) {
    Port& p = outputs_.at(port);
    const auto* bytes = static_cast<const uint8_t*>(line);
    p.queued.emplace_back(bytes, bytes + static_cast<std::size_t>(width_) * p.bytes_per_pixel);
}

nlohmann::json StreamBlock::report() const {
    const unsigned w = width_ ? unsigned(width_) : params_.max_width;
    const unsigned h = height_ ? unsigned(height_) : params_.max_height;
    const uint64_t lag = uint64_t(params_.window - 1) * w + (params_.window - 1) / 2;
    nlohmann::json buffers = nlohmann::json::array();
    for (const catalog::LineBuffer& b : resources_.line_buffers) buffers.push_back(b.report());
    const double cycle_s = period_.to_seconds();
    return {{"clock_hz", params_.clock_hz},
            {"ii", params_.ii},
            {"window", params_.window},
            {"depth_cycles", params_.depth},
            {"width", w},
            {"height", h},
            {"frames", stats_.frames},
            {"rejected_starts", stats_.rejected_starts},
            {"writes_while_running", stats_.writes_while_running},
            {"tlast_early", stats_.tlast_early},
            {"tlast_missing", stats_.tlast_missing},
            {"busy_ps", stats_.busy.value()},
            {"stall_in_ps", stats_.stall_in.value()},
            {"stall_out_ps", stats_.stall_out.value()},
            {"last_frame_ps", stats_.frame_time.value()},
            {"first_start_ps", stats_.first_start.value()},
            {"last_first_input_ps", stats_.last_first_in.value()},
            {"last_done_ps", stats_.last_done.value()},
            {"first_pixel_latency_ps", stats_.first_latency.value()},
            {"first_pixel_latency_cycles", lag * params_.ii + params_.depth},
            {"frame_cycles", uint64_t(w) * h * params_.ii},
            {"frame_time_s", double(uint64_t(w) * h * params_.ii) * cycle_s},
            {"line_buffers", buffers},
            {"bram18k", resources_.bram18k},
            {"resources", resources_.report()}};
}

}  // namespace stereovp
