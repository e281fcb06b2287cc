#include "models/accel/stream_block.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "models/common/trace_recorder.h"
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
    target_socket.register_transport_dbg(this, &StreamBlock::transport_dbg);
    // A bus access happens at its annotated time, a hardware change at the kernel's.
    regs_.set_instant_source([this] { return (sc_time_stamp() + access_delay_).value(); });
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
    if (trace_) track_ = trace_->track(trace_->process(name()), "frames");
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
                // A camera's FIFO drains at the rate this block takes pixels.
                if (channel && ports == &inputs_) channel->set_reader_pace(period_ * double(params_.ii));
                return;
            }
    throw std::invalid_argument(std::string(name()) + ": no stream port '" + port + "'");
}

AxiStreamChannel* StreamBlock::channel_of(const std::string& port) const {
    for (const auto* ports : {&inputs_, &outputs_})
        for (const Port& p : *ports)
            if (p.name == port) return p.channel;
    throw std::invalid_argument(std::string(name()) + ": no stream port '" + port + "'");
}

void StreamBlock::b_transport(tlm::tlm_generic_payload& trans, sc_time& delay) {
    access_delay_ = delay;
    serve_register_access(regs_, trans);
    access_delay_ = sc_core::SC_ZERO_TIME;
}

unsigned StreamBlock::transport_dbg(tlm::tlm_generic_payload& trans) { return serve_register_debug(regs_, trans); }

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
        run();
    }
}

void StreamBlock::set_lag(unsigned rows, unsigned pixels) {
    params_.lag_rows = rows;
    params_.lag_pixels = pixels;
}

void StreamBlock::delay_input(unsigned port, unsigned lines) { inputs_.at(port).delay = lines; }

// Nothing to stream; clearing ap_start even with auto_restart keeps it from spinning.
void StreamBlock::reject_start() {
    ++stats_.rejected_starts;
    regs_.clear_bits(hc::CTRL::offset, hc::CTRL::AP_START::mask);
    regs_.set_bits(hc::CTRL::offset, hc::CTRL::AP_READY::mask | hc::CTRL::AP_DONE::mask | hc::CTRL::AP_IDLE::mask);
    set_event(hc::ISR::AP_READY::mask | hc::ISR::AP_DONE::mask);
    running_ = false;
}

void StreamBlock::begin_run() {
    running_ = true;
    frame_start_ = sc_time_stamp();
    regs_.clear_bits(hc::CTRL::offset, hc::CTRL::AP_IDLE::mask | hc::CTRL::AP_READY::mask);
}

void StreamBlock::input_done() {
    // ap_ready: the last input is in; HLS clears ap_start here unless auto_restart.
    if (!(regs_.get(hc::CTRL::offset) & hc::CTRL::AUTO_RESTART::mask)) regs_.clear_bits(hc::CTRL::offset, hc::CTRL::AP_START::mask);
    regs_.set_bits(hc::CTRL::offset, hc::CTRL::AP_READY::mask);
    set_event(hc::ISR::AP_READY::mask);
}

void StreamBlock::end_run() {
    regs_.set_bits(hc::CTRL::offset, hc::CTRL::AP_DONE::mask | hc::CTRL::AP_IDLE::mask);
    set_event(hc::ISR::AP_DONE::mask);
    running_ = false;
}

void StreamBlock::run_frame() {
    // A refused size is not this block's frame: the report keeps the last one it ran.
    const uint32_t width = regs_.get(hc::WIDTH::offset), height = regs_.get(hc::HEIGHT::offset);
    begin_run();
    latch_parameters();
    const bool bad_size = width == 0 || height == 0 || width > params_.max_width || height > params_.max_height;
    if (bad_size) {
        if (warn_ && !warned_size_) {
            warned_size_ = true;
            warn_(std::string(name()) + " refused ap_start at " + sc_time_stamp().to_string() + ": WIDTH " +
                  std::to_string(width) + " x HEIGHT " + std::to_string(height) + " is outside 1.." +
                  std::to_string(params_.max_width) + " x 1.." + std::to_string(params_.max_height) +
                  " (its max_width x max_height); the frame is skipped and ap_done set at once"
                  " (later refusals are counted in rejected_starts)");
        }
        return reject_start();
    }
    width_ = int(width);
    height_ = int(height);
    if (!accept_parameters()) return reject_start();
    if (!timing_only_) begin_frame(width_, height_);
    unsigned delay = 0;
    for (const Port& p : inputs_) delay = std::max(delay, p.delay);
    steps_ = height_ + int(delay);
    // Lines whose pixels are still in the pipeline: its depth plus the pixel
    // look-ahead, in lines, and the line being written.
    const uint64_t row_cycles = uint64_t(width_) * params_.ii;
    pending_limit_ = std::size_t((params_.depth + params_.lag_pixels * params_.ii) / row_cycles) + 2;
    line_done_.assign(static_cast<std::size_t>(steps_), sc_time());
    emitted_ = 0;
    blanks_ = 0;
    saw_tlast_ = false;
    input_ended_ = false;
    std::vector<std::vector<uint8_t>> lines(inputs_.size());
    std::vector<const uint8_t*> ptrs(inputs_.size());
    for (int step = 0; step < steps_; ++step) {
        consume_line(step, lines, ptrs);
        if (timing_only_) produce_blank();
        else process_line(ptrs);
        emit_ready(step, false);
    }
    input_done();
    if (!inputs_.empty() && inputs_[0].channel && !saw_tlast_ && !input_ended_) ++stats_.tlast_missing;
    if (timing_only_)
        while (blanks_ < height_) produce_blank();
    else
        end_frame();
    emit_ready(steps_ - 1, true);
    while (!pending_.empty()) sc_core::wait(pending_popped_);  // ap_done: the last pixel is out
    finish_frame();
}

// ap_done, statistics and the frame's trace spans.
void StreamBlock::finish_frame() {
    if (trace_) {
        // Started before its data arrived (the firmware starts blocks first): show the wait apart.
        const uint64_t frame = stats_.frames;
        if (first_in_ > frame_start_)
            trace_->span(track_, "block", "wait for input", frame_start_, first_in_ - frame_start_, {{"frame", frame}});
        const uint64_t bytes = uint64_t(width_) * uint64_t(height_) * (outputs_.empty() ? 0 : outputs_[0].bytes_per_pixel);
        trace_->span(track_, "block", "frame", first_in_, sc_time_stamp() - first_in_,
                     {{"frame", frame}, {"width", uint64_t(width_)}, {"height", uint64_t(height_)}, {"bytes_out", bytes}});
    }
    stats_.add_frame(frame_start_, first_in_, sc_time_stamp());
    end_run();
}

void BlockFrameStats::add_frame(sc_time start, sc_time first_in, sc_time done) {
    if (frames == 0) first_start = start;
    ++frames;
    last_first_in = first_in;
    last_done = done;
    log.push_back({start, first_in, done});
    frame_time = done - start;
    busy += frame_time;
}

// Fills `line` with one image line of the port, reassembled from packets of any
// size; returns once the line's last byte has crossed the link.
// `first` is when the line's first byte crossed (now for a line of zeros).
StreamBlock::LineEnd StreamBlock::read_line(Port& port, std::vector<uint8_t>& line, sc_time& first) {
    const std::size_t need = static_cast<std::size_t>(width_) * port.bytes_per_pixel;
    line.resize(need);
    first = sc_time_stamp();
    if (!port.channel || input_ended_) {
        std::fill(line.begin(), line.end(), 0);
        return LineEnd::none;
    }
    sc_time ready = sc_time_stamp();
    const LineEnd end = assemble_line(port, line, first, ready);
    if (ready > sc_time_stamp()) sc_core::wait(ready - sc_time_stamp());
    return end;
}

StreamBlock::LineEnd StreamBlock::assemble_line(Port& port, std::vector<uint8_t>& line, sc_time& first, sc_time& ready) {
    const std::size_t need = line.size();
    // A short line (TLAST before its end) reads as zeros from there on.
    auto ended = [&](std::size_t have) {
        std::fill(line.begin() + static_cast<std::ptrdiff_t>(have), line.end(), 0);
        return have == need ? LineEnd::tlast : LineEnd::short_line;
    };
    // TLAST marks the packet's last byte, which may lie beyond this line (in carry).
    std::size_t have = std::min(need, port.carry.size());
    if (have > 0) {
        first = port.carry_times.of_byte(port.carry_base);
        ready = std::max(ready, port.carry_times.of_byte(port.carry_base + have - 1));
    }
    std::copy_n(port.carry.begin(), have, line.begin());  // carry may be empty (no data pointer)
    port.carry.erase(port.carry.begin(), port.carry.begin() + static_cast<std::ptrdiff_t>(have));
    port.carry_base += have;
    if (have > 0 && port.carry.empty() && port.carry_last) {
        port.carry_last = false;
        return ended(have);
    }
    while (have < need) {
        StreamPacket p;
        BeatTimes times;
        reading_ = {&port, current_line_};
        port.channel->read_beats(p, times);
        reading_ = {};
        if (have == 0) first = times.of_byte(0);
        if (have == 0 && p.data.size() == need) {
            // A whole line in one packet (block to block): take its buffer instead of copying.
            ready = std::max(ready, times.arrival);
            line.swap(p.data);
            port.carry.clear();
            return p.last ? LineEnd::tlast : LineEnd::none;
        }
        const std::size_t n = std::min(need - have, p.data.size());
        if (n > 0) ready = std::max(ready, times.of_byte(n - 1));
        std::copy_n(p.data.begin(), n, line.begin() + static_cast<std::ptrdiff_t>(have));
        port.carry.assign(p.data.begin() + static_cast<std::ptrdiff_t>(n), p.data.end());
        port.carry_times = times;
        port.carry_base = n;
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

void StreamBlock::consume_line(int step, std::vector<std::vector<uint8_t>>& lines, std::vector<const uint8_t*>& ptrs) {
    const sc_time asked = sc_time_stamp();  // after any wait for room in the pipeline: back-pressure, not input stall
    sc_time line_start;
    bool early = false;
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
        Port& port = inputs_[i];
        const int y = step - int(port.delay);
        ptrs[i] = nullptr;
        if (y < 0 || y >= height_) continue;
        current_line_ = y;
        sc_time first = sc_time_stamp();
        const LineEnd end = read_line(port, lines[i], first);
        line_start = std::max(line_start, first);
        ptrs[i] = lines[i].data();
        if (end == LineEnd::none) continue;
        if (end == LineEnd::tlast && y == height_ - 1) saw_tlast_ = true;
        else early = true;
    }
    if (early && !input_ended_) {
        input_ended_ = true;  // a short image: the rest of the frame is zeros
        ++stats_.tlast_early;
    }
    // A line takes W x II cycles from when the block had its previous line and the
    // first pixel of this one, whichever is later: it cannot work ahead of its data.
    const sc_time pace = period_ * double(uint64_t(width_) * params_.ii);
    const sc_time previous = step == 0 ? frame_start_ : line_done_[step - 1];
    const sc_time target = std::max(previous, line_start) + pace;
    if (sc_time_stamp() < target) sc_core::wait(target - sc_time_stamp());
    const sc_time paced = std::max(previous + pace, asked);  // where it would be with its data on time
    if (sc_time_stamp() > paced) stats_.stall_in += sc_time_stamp() - paced;
    line_done_[step] = sc_time_stamp();
    if (step == 0) {
        const sc_time first = period_ * double(uint64_t(width_ - 1) * params_.ii);
        first_in_ = std::max(frame_start_, line_done_[0] > first ? line_done_[0] - first : sc_time());
    }
}

// When the last pixel of output line j leaves: in(min(p + lag, last)) + depth.
sc_time StreamBlock::ready_time(int j) const {
    const int64_t w = width_, rows = params_.lag_rows;
    const int64_t lag = rows * w + params_.lag_pixels;
    const int64_t y_in = std::min<int64_t>(j + rows, steps_ - 1);
    const int64_t pixels = (j + 1) * w + lag - (y_in + 1) * w;
    return line_done_[static_cast<std::size_t>(y_in)] + period_ * double(params_.depth) +
           period_ * double(uint64_t(pixels) * params_.ii);
}

void StreamBlock::emit_ready(int y_done, bool tail) {
    const int rows = static_cast<int>(params_.lag_rows);
    while (emitted_ < height_ && (tail || emitted_ + rows <= y_done)) {
        bool have = true;
        for (const Port& p : outputs_) have = have && !p.queued.empty();
        if (!have) break;
        // The pipeline is full of lines the output cannot take: the input waits.
        waiting_room_ = pending_.size() >= pending_limit_;
        while (pending_.size() >= pending_limit_) sc_core::wait(pending_popped_);
        waiting_room_ = false;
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
        // The line's pixels left the pipeline over its last W x II cycles.
        const sc_time duration = period_ * double(uint64_t(width_) * params_.ii);
        const sc_time start = sc_time_stamp();
        writing_ = {&p, line.index};
        p.channel->write_produced(std::move(packet), line.ready > duration ? line.ready - duration : sc_time());
        writing_ = {};
        stats_.stall_out += sc_time_stamp() - start;
    }
    ++stats_.lines_out;
}

void StreamBlock::produce(unsigned port, const void* line) {
    Port& p = outputs_.at(port);
    const auto* bytes = static_cast<const uint8_t*>(line);
    p.queued.emplace_back(bytes, bytes + static_cast<std::size_t>(width_) * p.bytes_per_pixel);
}

// One line per step, ahead of any kernel: emission then follows the lag alone,
// which is what it follows in full mode too, where a kernel's line is ready by
// the step its window needs (the timing-only tests compare both modes).
void StreamBlock::produce_blank() {
    if (blanks_ >= height_) return;
    for (Port& p : outputs_) p.queued.emplace_back(static_cast<std::size_t>(width_) * p.bytes_per_pixel, uint8_t{0});
    ++blanks_;
}

std::vector<std::string> StreamBlock::activity() const {
    std::vector<std::string> out;
    auto stream = [](const Port* p) { return p->channel ? " (stream " + p->channel->name() + ")" : std::string(); };
    if (reading_.port)
        out.push_back("waiting for input line " + std::to_string(reading_.line) + " of " + std::to_string(height_) +
                      " on " + reading_.port->name + stream(reading_.port));
    if (writing_.port)
        out.push_back("blocked writing output line " + std::to_string(writing_.line) + " of " + std::to_string(height_) +
                      " to " + writing_.port->name + stream(writing_.port) + ": its reader takes no data");
    else if (waiting_room_)
        out.push_back("input held: the pipeline is full of output lines not yet written");
    return out;
}

nlohmann::json StreamBlock::report() const {
    nlohmann::json r = stream_block_report(params_, resources_, stats_, unsigned(width_), unsigned(height_), running_, period_);
    report_extra(r);
    return r;
}

nlohmann::json stream_block_report(const StreamBlockParams& params, const catalog::Resources& resources,
                                   const BlockFrameStats& stats, unsigned width, unsigned height, bool running,
                                   sc_time period) {
    const unsigned w = width ? width : params.max_width;
    const unsigned h = height ? height : params.max_height;
    const uint64_t lag = uint64_t(params.lag_rows) * w + params.lag_pixels;
    nlohmann::json buffers = nlohmann::json::array();
    for (const catalog::LineBuffer& b : resources.line_buffers) buffers.push_back(b.report());
    nlohmann::json log = nlohmann::json::array();
    for (const auto& f : stats.log) log.push_back({f.start.value(), f.first_in.value(), f.done.value()});
    const double cycle_s = period.to_seconds();
    return {{"clock_hz", params.clock_hz},
            {"ii", params.ii},
            {"window", params.window},
            {"lag_rows", params.lag_rows},
            {"lag_pixels", params.lag_pixels},
            {"depth_cycles", params.depth},
            {"width", w},
            {"height", h},
            {"frames", stats.frames},
            {"running", running},
            {"rejected_starts", stats.rejected_starts},
            {"writes_while_running", stats.writes_while_running},
            {"tlast_early", stats.tlast_early},
            {"tlast_missing", stats.tlast_missing},
            {"busy_ps", stats.busy.value()},
            {"stall_in_ps", stats.stall_in.value()},
            {"stall_out_ps", stats.stall_out.value()},
            {"last_frame_ps", stats.frame_time.value()},
            {"first_start_ps", stats.first_start.value()},
            {"last_first_input_ps", stats.last_first_in.value()},
            {"last_done_ps", stats.last_done.value()},
            {"first_pixel_latency_ps", stats.first_latency.value()},
            {"first_pixel_latency_cycles", lag * params.ii + params.depth},
            {"frame_cycles", uint64_t(w) * h * params.ii},
            {"frame_time_s", double(uint64_t(w) * h * params.ii) * cycle_s},
            {"line_buffers", buffers},
            {"bram18k", resources.bram18k},
            {"frame_log_ps", log},
            {"resources", resources.report()}};
}

}  // namespace stereovp
