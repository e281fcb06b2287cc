#include "models/stream/axi_stream.h"

#include <cmath>
#include <stdexcept>

#include "models/common/trace_recorder.h"

namespace stereovp {

using sc_core::sc_time;
using sc_core::sc_time_stamp;

AxiStreamChannel::AxiStreamChannel(std::string name, unsigned width_bits, unsigned depth_beats, uint64_t clock_hz)
    : name_(std::move(name)),
      width_bytes_(width_bits / 8),
      capacity_(uint64_t{width_bits / 8} * depth_beats),
      clock_hz_(clock_hz),
      period_(clock_hz ? sc_time::from_value(static_cast<uint64_t>(std::llround(1e12 / double(clock_hz)))) : sc_time()) {
    if (width_bits == 0 || width_bits % 8 != 0 || depth_beats == 0)
        throw std::invalid_argument(name_ + ": stream width must be whole bytes and depth at least 1");
    if (clock_hz == 0) throw std::invalid_argument(name_ + ": a stream needs a clock");
}

bool AxiStreamChannel::admit(StreamPacket& packet, const sc_core::sc_event* wake, const Cancelled& cancelled) {
    const sc_time start = sc_time_stamp();
    while (!fits(packet)) {
        if (wake) sc_core::wait(read_ | *wake);
        else sc_core::wait(read_);
        if (cancelled && cancelled()) {
            writer_stall_ += sc_time_stamp() - start;
            return false;
        }
    }
    writer_stall_ += sc_time_stamp() - start;
    return true;
}

// Books the packet's beats on the link after the packets before it and queues
// it; readers see each beat only once it has crossed. The writer goes on: the
// FIFO's capacity is what holds it back.
void AxiStreamChannel::enqueue(StreamPacket&& packet, sc_time first_beat) {
    const uint64_t beats = (packet.data.size() + width_bytes_ - 1) / width_bytes_;
    const sc_time on_wire = period_ * double(beats);
    const sc_time begin = std::max(first_beat, wire_free_);
    const sc_time arrival = std::max(begin + on_wire, sc_time_stamp());
    wire_free_ = arrival;
    push(std::move(packet), {begin, arrival, std::max<uint64_t>(beats, 1), width_bytes_}, on_wire);
}

void AxiStreamChannel::push(StreamPacket&& packet, const BeatTimes& times, sc_time on_wire) {
    busy_ += on_wire;
    held_ += packet.data.size();
    bytes_ += packet.data.size();
    ++packets_;
    last_count_ += packet.last;
    user_count_ += packet.user;
    queue_.push_back({std::move(packet), times});
    written_.notify(sc_core::SC_ZERO_TIME);
    trace_fill();
}

void AxiStreamChannel::pull(sc_time asked) {
    if (!source_ || !queue_.empty()) return;
    StreamPacket packet;
    BeatTimes times;
    if (!source_->pull(asked, packet, times)) return;
    const uint64_t beats = (packet.data.size() + width_bytes_ - 1) / width_bytes_;
    times.beats = std::max<uint64_t>(beats, 1);
    times.width_bytes = width_bytes_;
    push(std::move(packet), times, period_ * double(beats));
}

void AxiStreamChannel::set_trace(TraceRecorder* trace) {
    trace_ = trace;
    if (trace_) trace_pid_ = trace_->process("AXI-Stream FIFOs");
}

void AxiStreamChannel::trace_fill() {
    if (trace_) trace_->counter(trace_pid_, name_ + " fill bytes", sc_time_stamp(), double(held_));
}

bool AxiStreamChannel::write(StreamPacket&& packet, const sc_core::sc_event* wake, const Cancelled& cancelled) {
    if (!admit(packet, wake, cancelled)) return false;
    enqueue(std::move(packet), sc_time_stamp());
    return true;
}

void AxiStreamChannel::write_produced(StreamPacket&& packet, sc_time first_beat) {
    admit(packet, nullptr, {});
    enqueue(std::move(packet), first_beat);
}

bool AxiStreamChannel::write_timed(StreamPacket&& packet, const std::vector<sc_time>& offered,
                                   const sc_core::sc_event* wake, const Cancelled& cancelled) {
    const uint64_t beats = (packet.data.size() + width_bytes_ - 1) / width_bytes_;
    if (offered.size() != beats) throw std::invalid_argument(name_ + ": write_timed needs one time per beat");
    const sc_time asked = sc_time_stamp();
    if (!admit(packet, wake, cancelled)) return false;
    const sc_time admitted = sc_time_stamp();
    BeatTimes times;
    times.beats = std::max<uint64_t>(beats, 1);
    times.width_bytes = width_bytes_;
    times.each.reserve(beats);
    sc_time crossed = wire_free_;
    for (const sc_time& o : offered) {
        crossed = std::max(admitted > asked ? std::max(o, admitted) : o, crossed) + period_;
        times.each.push_back(crossed);
    }
    times.begin = beats ? times.each.front() - period_ : admitted;
    times.arrival = beats ? crossed : admitted;
    wire_free_ = std::max(wire_free_, times.arrival);
    push(std::move(packet), times, period_ * double(beats));
    return true;
}

bool AxiStreamChannel::take(StreamPacket& packet, BeatTimes& times, bool whole, const sc_core::sc_event* wake,
                            const Cancelled& cancelled) {
    const sc_time start = sc_time_stamp();
    for (;;) {
        pull(start);
        if (queue_.empty()) {
            if (wake) sc_core::wait(written_ | *wake);
            else sc_core::wait(written_);
        } else {
            // Beats still on the wire: wait for the last one, or the first for a partial reader.
            const BeatTimes& t = queue_.front().times;
            const sc_time due = whole ? t.arrival : t.of_byte(0);
            if (due <= sc_time_stamp()) break;
            if (wake) sc_core::wait(due - sc_time_stamp(), *wake);
            else sc_core::wait(due - sc_time_stamp());
        }
        if (cancelled && cancelled()) {
            reader_stall_ += sc_time_stamp() - start;
            return false;
        }
    }
    reader_stall_ += sc_time_stamp() - start;
    pop_front(packet, times);
    return true;
}

void AxiStreamChannel::pop_front(StreamPacket& packet, BeatTimes& times) {
    packet = std::move(queue_.front().packet);
    times = queue_.front().times;
    queue_.pop_front();
    held_ -= packet.data.size();
    read_.notify(sc_core::SC_ZERO_TIME);
    trace_fill();
}

bool AxiStreamChannel::poll(StreamPacket& packet, BeatTimes& times, sc_time by) {
    pull(by);
    if (queue_.empty() || queue_.front().times.of_byte(0) > by) return false;
    pop_front(packet, times);
    return true;
}

bool AxiStreamChannel::read(StreamPacket& packet, const sc_core::sc_event* wake, const Cancelled& cancelled) {
    BeatTimes times;
    return take(packet, times, true, wake, cancelled);
}

bool AxiStreamChannel::read_beats(StreamPacket& packet, BeatTimes& times, const sc_core::sc_event* wake,
                                  const Cancelled& cancelled) {
    return take(packet, times, false, wake, cancelled);
}

nlohmann::json AxiStreamChannel::report() const {
    return {{"width_bits", width_bytes_ * 8},
            {"clock_hz", clock_hz_},
            {"capacity_bytes", capacity_},
            {"bytes", bytes_},
            {"packets", packets_},
            {"tlast", last_count_},
            {"tuser", user_count_},
            {"busy_ps", busy_.value()},
            {"writer_stall_ps", writer_stall_.value()},
            {"reader_stall_ps", reader_stall_.value()}};
}

}  // namespace stereovp
