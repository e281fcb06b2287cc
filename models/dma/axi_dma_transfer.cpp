// The data-moving half of the AXI DMA: one thread per channel.
#include <algorithm>

#include "models/bus/interconnect.h"
#include "models/dma/axi_dma.h"
#include "stereovp/regs/axi_dma.h"

namespace stereovp {

namespace sr_bits = regs::axi_dma::MM2S_DMASR;

namespace {
constexpr uint64_t axi_boundary = 4096;  // an AXI burst must not cross a 4 KiB boundary
}

uint64_t AxiDma::channel_address(const Channel& ch) const {
    return (uint64_t{regs_.get(ch.address_msb)} << 32) | regs_.get(ch.address);
}

uint32_t AxiDma::burst_bytes(uint64_t address, uint64_t remaining) const {
    const uint64_t max_bytes = uint64_t(params_.max_burst) * uint64_t(params_.data_width / 8);
    const uint64_t to_boundary = axi_boundary - (address % axi_boundary);
    return static_cast<uint32_t>(std::min({remaining, max_bytes, to_boundary}));
}

AxiDma::Response AxiDma::move_data(uint64_t address, uint8_t* data, uint32_t bytes, bool write) {
    data_trans_.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
    data_trans_.set_address(address);
    data_trans_.set_data_ptr(data);
    data_trans_.set_data_length(bytes);
    data_trans_.set_streaming_width(bytes);
    data_trans_.set_byte_enable_ptr(nullptr);
    data_trans_.set_dmi_allowed(false);
    data_trans_.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    // Timing comes from the interconnect model, so the functional path's delay is not used.
    sc_core::sc_time ignored = sc_core::SC_ZERO_TIME;
    initiator_socket->b_transport(data_trans_, ignored);
    switch (data_trans_.get_response_status()) {
    case tlm::TLM_OK_RESPONSE: return Response::ok;
    case tlm::TLM_ADDRESS_ERROR_RESPONSE: return Response::decode_error;
    default: return Response::slave_error;
    }
}

uint32_t AxiDma::error_bit(Response r) {
    return r == Response::decode_error ? sr_bits::DMADECERR::mask : sr_bits::DMASLVERR::mask;
}

bool AxiDma::wait_for_slot(Channel& ch, uint64_t generation) {
    while (!ch.bus->can_issue()) {
        sc_core::wait(ch.bus->completed_event() | ch.abort);
        if (ch.generation != generation) return false;
        if (!ch.s2mm && !push_completed(ch, generation)) return false;
    }
    return true;
}

// MM2S: hands finished bursts to the stream in issue order.
bool AxiDma::push_completed(Channel& ch, uint64_t generation) {
    for (;;) {
        while (!ch.done_tags.empty() && !ch.in_flight.empty() && ch.done_tags.front() < ch.in_flight.front().first)
            ch.done_tags.pop_front();  // a burst of a transfer that a reset abandoned
        if (ch.in_flight.empty() || ch.done_tags.empty()) return true;
        // Bursts of one channel complete in issue order: they share every stage, each FIFO per requester.
        ch.done_tags.pop_front();
        StreamPacket packet = std::move(ch.in_flight.front().second);
        ch.in_flight.pop_front();
        if (!ch.stream) continue;
        ch.on_stream = true;
        const bool written =
            ch.stream->write(std::move(packet), &ch.abort, [&ch, generation] { return ch.generation != generation; });
        ch.on_stream = false;
        if (!written) return false;
    }
}

bool AxiDma::drain(Channel& ch, uint64_t generation) {
    while (ch.bus->in_flight() > 0) {
        sc_core::wait(ch.bus->completed_event() | ch.abort);
        if (ch.generation != generation) return false;
        if (!ch.s2mm && !push_completed(ch, generation)) return false;
    }
    return ch.s2mm || push_completed(ch, generation);
}

void AxiDma::wait_for_start(Channel& ch) {
    while (!ch.start_pending) sc_core::wait(ch.start);
    ch.start_pending = false;
    // A start written while an aborted run was still unwinding is seen late; begin at its own time.
    if (ch.start_at > sc_core::sc_time_stamp()) sc_core::wait(ch.start_at - sc_core::sc_time_stamp());
}

void AxiDma::mm2s_thread() {
    for (;;) {
        wait_for_start(mm2s_);
        run_mm2s(mm2s_.generation);
    }
}

void AxiDma::s2mm_thread() {
    for (;;) {
        wait_for_start(s2mm_);
        run_s2mm(s2mm_.generation);
    }
}

void AxiDma::run_mm2s(uint64_t generation) {
    Channel& ch = mm2s_;
    const uint64_t base = ch.address_at_start;
    const uint64_t length = ch.length_at_start;
    ch.transfer_bytes = 0;
    uint32_t error = 0;
    for (uint64_t offset = 0; offset < length && running(ch);) {
        if (!wait_for_slot(ch, generation)) return;
        const uint32_t n = burst_bytes(base + offset, length - offset);
        StreamPacket packet;
        packet.data.resize(n);
        const Response r = move_data(base + offset, packet.data.data(), n, false);
        if (r != Response::ok) {
            error = error_bit(r);
            break;
        }
        offset += n;
        packet.last = offset == length;
        const uint64_t tag = ch.next_tag++;
        ch.in_flight.emplace_back(tag, std::move(packet));
        ch.bus->issue(tag, base + offset - n, n, false);
        ch.transfer_bytes += n;
        ch.bytes += n;
        if (!push_completed(ch, generation)) return;
    }
    if (!drain(ch, generation)) return;
    finish(ch, error);
}

void AxiDma::run_s2mm(uint64_t generation) {
    Channel& ch = s2mm_;
    const uint64_t base = ch.address_at_start;
    const uint64_t capacity = ch.length_at_start;
    // A reset abandons the transfer; RS = 0 (also from an MM2S error) ends it at a packet boundary.
    auto cancelled = [this, &ch, generation] { return ch.generation != generation || !running(ch); };
    uint64_t received = 0;
    uint32_t error = 0;
    ch.transfer_bytes = 0;
    for (bool last = false; !last && !error && running(ch);) {
        StreamPacket packet;
        if (!ch.stream) {
            ch.on_stream = true;
            sc_core::wait(ch.abort);  // nothing will ever arrive
            ch.on_stream = false;
            if (ch.generation != generation) return;
            continue;
        }
        ch.on_stream = true;
        const bool got = ch.stream->read(packet, &ch.abort, cancelled);
        ch.on_stream = false;
        if (!got) {
            if (ch.generation != generation) return;
            continue;
        }
        last = packet.last;
        if (received + packet.data.size() > capacity) {
            error = sr_bits::DMAINTERR::mask;  // the packet is longer than the buffer left
            break;
        }
        for (uint64_t offset = 0; offset < packet.data.size();) {
            if (!wait_for_slot(ch, generation)) return;
            const uint64_t address = base + received;
            const uint32_t n = burst_bytes(address, packet.data.size() - offset);
            const Response r = move_data(address, packet.data.data() + offset, n, true);
            if (r != Response::ok) {
                error = error_bit(r);
                break;
            }
            ch.bus->issue(ch.next_tag++, address, n, true);
            offset += n;
            received += n;
            ch.transfer_bytes += n;
            ch.bytes += n;
        }
    }
    if (!drain(ch, generation)) return;
    ch.done_tags.clear();
    regs_.set(ch.length, static_cast<uint32_t>(received));  // PG021: S2MM_LENGTH reads back the bytes received
    finish(ch, error);
}

}  // namespace stereovp
