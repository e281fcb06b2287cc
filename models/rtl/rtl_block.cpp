#include "models/rtl/rtl_block.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace stereovp {

using sc_core::sc_time;
using sc_core::sc_time_stamp;

namespace {

// ap_ctrl_hs offsets (gen/schema/hls.yaml): what the model watches the bus write.
constexpr uint32_t kCtrl = 0x00, kWidth = 0x10, kHeight = 0x18;
constexpr uint32_t kApStart = 0x1, kAutoRestart = 0x80;
// An AXI4-Lite access the RTL leaves unanswered this long is a hung slave.
constexpr int kAccessLimit = 1000;

}  // namespace

RtlBlock::RtlBlock(sc_core::sc_module_name name, std::unique_ptr<VerilatedBlock> rtl, const HlsBlockSpec& spec)
    : sc_module(name),
      target_socket("target_socket"),
      rtl_(std::move(rtl)),
      params_(spec.params),
      resources_(spec.resources),
      period_(sc_time::from_value(static_cast<uint64_t>(std::llround(1e12 / double(params_.clock_hz))))) {
    for (const catalog::StreamPort& s : spec.ports) {
        auto pins = std::find_if(rtl_->streams.begin(), rtl_->streams.end(), [&](const StreamPins& p) { return p.name == s.name; });
        if (pins == rtl_->streams.end() || pins->input != (s.dir == catalog::PortDir::in))
            throw std::logic_error(std::string(this->name()) + ": the Verilated model has no " +
                                   (s.dir == catalog::PortDir::in ? "input" : "output") + " stream " + s.name);
        port_names_.push_back(s.name);
        if (pins->input) {
            InPort p;
            p.pins = &*pins;
            p.bytes = s.bytes();
            inputs_.push_back(std::move(p));
        } else {
            OutPort o;
            o.pins = &*pins;
            o.bytes = s.bytes();
            outputs_.push_back(std::move(o));
        }
    }
    // Out of reset before time starts: ap_rst_n low over a few edges, as the harness does.
    rtl_->ap_rst_n.set(0);
    for (int i = 0; i < 5; ++i) {
        if (i == 4) rtl_->ap_rst_n.set(1);
        rtl_->ap_clk.set(0);
        rtl_->eval();
        rtl_->ap_clk.set(1);
        rtl_->eval();
    }
    target_socket.register_b_transport(this, &RtlBlock::b_transport);
    SC_THREAD(thread);
}

void RtlBlock::connect(const std::string& port, AxiStreamChannel* channel, bool beat_packets) {
    for (InPort& p : inputs_)
        if (p.pins->name == port) return void(p.channel = channel);
    for (OutPort& o : outputs_)
        if (o.pins->name == port) {
            o.channel = channel;
            o.beat_packets = beat_packets;
            return;
        }
    throw std::invalid_argument(std::string(name()) + ": no stream port '" + port + "'");
}

std::vector<std::string> RtlBlock::port_names() const { return port_names_; }

// The RTL holds no state that changes while idle: its clock resumes at the current edge.
void RtlBlock::catch_up() {
    const uint64_t p = period_.value();
    cycle_ = std::max<uint64_t>(cycle_, (sc_time_stamp().value() + p - 1) / p);
}

void RtlBlock::b_transport(tlm::tlm_generic_payload& trans, sc_time&) {
    const uint64_t addr = trans.get_address();
    const unsigned len = trans.get_data_length();
    if (trans.get_byte_enable_ptr() || trans.get_streaming_width() < len) {
        trans.set_response_status(tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
        return;
    }
    if (len == 0 || len > 4 || (addr & 3) + len > 4) {
        trans.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
        return;
    }
    const unsigned shift = unsigned(addr & 3) * 8;
    Access a;
    a.write = trans.is_write();
    a.addr = uint32_t(addr & ~uint64_t{3});
    a.strb = ((1u << len) - 1) << (addr & 3);
    if (a.write) {
        uint32_t v = 0;
        std::memcpy(&v, trans.get_data_ptr(), len);
        a.data = v << shift;
    }
    if (!busy()) catch_up();
    access_ = &a;
    for (int n = 0; !a.done && n < kAccessLimit; ++n) edge();
    access_ = nullptr;
    if (!a.done) {
        trans.set_response_status(tlm::TLM_GENERIC_ERROR_RESPONSE);
        return;
    }
    if (!a.write) {
        const uint32_t v = a.rdata >> shift;
        std::memcpy(trans.get_data_ptr(), &v, len);
    }
    trans.set_response_status(a.resp ? tlm::TLM_ADDRESS_ERROR_RESPONSE : tlm::TLM_OK_RESPONSE);
    if (busy()) wake_.notify(sc_core::SC_ZERO_TIME);
}

void RtlBlock::thread() {
    for (;;) {
        while (!busy()) sc_core::wait(wake_);
        catch_up();
        const sc_time t = edge_time(cycle_);
        if (t > sc_time_stamp()) {
            sc_core::wait(t - sc_time_stamp());
            continue;  // bus accesses may have run edges meanwhile
        }
        edge();
        for (OutPort& o : outputs_)
            while (!o.ready.empty()) {
                const sc_time before = sc_time_stamp();
                auto& [packet, first] = o.ready.front();
                if (o.channel) o.channel->write_produced(std::move(packet), first);
                o.ready.pop_front();
                // A full link freezes the whole pipeline (its enable needs every output
                // taken), so the clock stops with it: no edge is lost.
                stats_.stall_out += sc_time_stamp() - before;
            }
    }
}

void RtlBlock::edge() {
    const sc_time now = edge_time(cycle_);
    drive_inputs(now);
    for (OutPort& o : outputs_) o.pins->tready.set(o.ready.empty());
    drive_axil();
    rtl_->ap_clk.set(0);
    rtl_->eval();
    // Handshakes happen at this edge on the values just settled.
    bool starved = false;
    std::vector<bool> took(inputs_.size());
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
        const bool ready = inputs_[i].pins->tready.get() != 0;
        took[i] = inputs_[i].offered && ready;
        starved = starved || (ready && !inputs_[i].offered);
    }
    bool all_out = false;
    sample_outputs(now, all_out);
    sample_axil();
    rtl_->ap_clk.set(1);
    rtl_->eval();
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
        if (!took[i]) continue;
        InPort& p = inputs_[i];
        p.next += p.bytes;
        p.offered = false;
        if (running_ && !have_first_in_) have_first_in_ = true, first_in_ = now;
    }
    if (running_ && starved) stats_.stall_in += period_;
    irq.set(rtl_->interrupt.get() != 0);
    ++cycle_;
    ++edges_;
    if (access_ && access_->done && access_->write) on_write(access_->addr, access_->data);
    if (all_out) end_frame(now);
    if (!running_ && start_pending_) start_frame(now);
}

void RtlBlock::drive_inputs(sc_time now) {
    for (InPort& p : inputs_) {
        if (!p.offered) {
            if (p.next >= p.packet.data.size()) {
                if (!p.channel || !p.channel->poll(p.packet, p.times, now)) {
                    p.pins->tvalid.set(0);
                    continue;
                }
                p.next = 0;
            }
            if (p.times.of_byte(p.next) > now) {
                p.pins->tvalid.set(0);
                continue;
            }
            uint64_t v = 0;
            std::memcpy(&v, p.packet.data.data() + p.next, std::min<std::size_t>(p.bytes, p.packet.data.size() - p.next));
            p.pins->tdata.set(v);
            p.pins->tlast.set(p.packet.last && p.next + p.bytes >= p.packet.data.size());
            p.pins->tuser.set(p.packet.user && p.next == 0);
            p.offered = true;
        }
        p.pins->tvalid.set(1);
    }
}

void RtlBlock::sample_outputs(sc_time now, bool& all_out) {
    const uint64_t total = uint64_t(width_) * height_;
    bool stalled = false;
    all_out = running_ && !outputs_.empty();
    for (OutPort& o : outputs_) {
        const bool valid = o.pins->tvalid.get();
        if (!valid || !o.ready.empty()) {
            stalled = stalled || valid;
            all_out = all_out && o.beats >= total;
            continue;
        }
        if (o.chunk.data.empty()) {
            o.first = now;
            o.chunk.user = o.beats == 0;
        }
        const uint64_t v = o.pins->tdata.get();
        const auto* b = reinterpret_cast<const uint8_t*>(&v);
        o.chunk.data.insert(o.chunk.data.end(), b, b + o.bytes);
        ++o.beats;
        if (running_ && !have_first_out_ && &o == &outputs_.front()) {
            have_first_out_ = true;
            first_out_ = now;
        }
        o.chunk.last = o.beats == total;
        if (o.beat_packets || o.chunk.last || o.chunk.data.size() >= std::size_t(width_) * o.bytes) hand_over(o);
        all_out = all_out && o.beats >= total;
    }
    if (running_ && stalled) stats_.stall_out += period_;
}

void RtlBlock::hand_over(OutPort& o) {
    o.ready.emplace_back(std::move(o.chunk), o.first);
    o.chunk = StreamPacket();
}

void RtlBlock::drive_axil() {
    const AxiLitePins& b = rtl_->axil;
    const Access* a = access_;
    const bool w = a && a->write, r = a && !a->write;
    b.awaddr.set(w ? a->addr : 0);
    b.awvalid.set(w && !a->addr_done);
    b.wdata.set(w ? a->data : 0);
    b.wstrb.set(w ? a->strb : 0);
    b.wvalid.set(w && !a->data_done);
    b.bready.set(w && a->addr_done && a->data_done);
    b.araddr.set(r ? a->addr : 0);
    b.arvalid.set(r && !a->addr_done);
    b.rready.set(r && a->addr_done);
}

void RtlBlock::sample_axil() {
    Access* a = access_;
    if (!a || a->done) return;
    const AxiLitePins& b = rtl_->axil;
    if (a->write) {
        const bool response = a->addr_done && a->data_done && b.bvalid.get();
        if (b.awvalid.get() && b.awready.get()) a->addr_done = true;
        if (b.wvalid.get() && b.wready.get()) a->data_done = true;
        if (response) a->done = true, a->resp = uint32_t(b.bresp.get());
    } else {
        const bool data = a->addr_done && b.rvalid.get();
        if (b.arvalid.get() && b.arready.get()) a->addr_done = true;
        if (data) a->done = true, a->resp = uint32_t(b.rresp.get()), a->rdata = uint32_t(b.rdata.get());
    }
}

void RtlBlock::on_write(uint32_t addr, uint32_t data) {
    if (addr == kWidth) width_reg_ = data & 0xFFFF;
    if (addr == kHeight) height_reg_ = data & 0xFFFF;
    if (addr != kCtrl) return;
    auto_restart_ = data & kAutoRestart;
    if (data & kApStart) start_pending_ = true;
}

// The RTL starts at the edge after AP_START is written (or after the previous
// frame's last beat with AUTO_RESTART) and latches WIDTH x HEIGHT then.
void RtlBlock::start_frame(sc_time now) {
    start_pending_ = false;
    running_ = true;
    width_ = width_reg_;
    height_ = height_reg_;
    frame_start_ = now;
    have_first_in_ = have_first_out_ = false;
    for (OutPort& o : outputs_) o.beats = 0;
    if (width_ == 0 || height_ == 0 || width_ > params_.max_width || height_ > params_.max_height) {
        ++stats_.rejected_starts;  // the RTL sets AP_DONE at once: nothing to stream
        width_ = height_ = 0;
        end_frame(now);
    }
}

void RtlBlock::end_frame(sc_time now) {
    running_ = false;
    if (!have_first_in_) first_in_ = frame_start_;
    stats_.first_latency = have_first_out_ && first_out_ > first_in_ ? first_out_ - first_in_ : sc_time();
    stats_.lines_out += outputs_.empty() ? 0 : height_;
    // AP_DONE is set by the edge that took the last output beat.
    stats_.add_frame(frame_start_, first_in_, now);
    if (auto_restart_) start_pending_ = true;
}

std::vector<std::string> RtlBlock::activity() const {
    std::vector<std::string> out;
    if (!running_) return out;
    auto stream = [](const AxiStreamChannel* c) { return c ? " (stream " + c->name() + ")" : std::string(); };
    for (const InPort& p : inputs_)
        if (!p.offered)
            out.push_back("RTL waiting for input on " + p.pins->name + stream(p.channel));
    for (const OutPort& o : outputs_)
        if (!o.ready.empty())
            out.push_back("RTL blocked writing " + o.pins->name + stream(o.channel) + ": its reader takes no data");
    return out;
}

nlohmann::json RtlBlock::report() const {
    nlohmann::json r = stream_block_report(params_, resources_, stats_, width_, height_, running_, period_);
    r["implementation"] = "rtl";
    r["rtl_edges"] = edges_;
    return r;
}

}  // namespace stereovp
