#include "models/stream/axi_stream.h"

#include <stdexcept>

namespace stereovp {

AxiStreamChannel::AxiStreamChannel(std::string name, unsigned width_bits, unsigned depth_beats)
    : name_(std::move(name)), width_bytes_(width_bits / 8), capacity_(uint64_t{width_bits / 8} * depth_beats) {
    if (width_bits == 0 || width_bits % 8 != 0 || depth_beats == 0)
        throw std::invalid_argument(name_ + ": stream width must be whole bytes and depth at least 1");
}

bool AxiStreamChannel::write(StreamPacket&& packet, const sc_core::sc_event* wake, const Cancelled& cancelled) {
    const sc_core::sc_time start = sc_core::sc_time_stamp();
    while (!fits(packet)) {
        if (wake) sc_core::wait(read_ | *wake);
        else sc_core::wait(read_);
        if (cancelled && cancelled()) {
            writer_stall_ += sc_core::sc_time_stamp() - start;
            return false;
        }
    }
    writer_stall_ += sc_core::sc_time_stamp() - start;
    held_ += packet.data.size();
    bytes_ += packet.data.size();
    ++packets_;
    last_count_ += packet.last;
    user_count_ += packet.user;
    queue_.push_back(std::move(packet));
    written_.notify(sc_core::SC_ZERO_TIME);
    return true;
}

bool AxiStreamChannel::read(StreamPacket& packet, const sc_core::sc_event* wake, const Cancelled& cancelled) {
    const sc_core::sc_time start = sc_core::sc_time_stamp();
    while (queue_.empty()) {
        if (wake) sc_core::wait(written_ | *wake);
        else sc_core::wait(written_);
        if (cancelled && cancelled()) {
            reader_stall_ += sc_core::sc_time_stamp() - start;
            return false;
        }
    }
    reader_stall_ += sc_core::sc_time_stamp() - start;
    packet = std::move(queue_.front());
    queue_.pop_front();
    held_ -= packet.data.size();
    read_.notify(sc_core::SC_ZERO_TIME);
    return true;
}

nlohmann::json AxiStreamChannel::report() const {
    return {{"width_bits", width_bytes_ * 8},
            {"capacity_bytes", capacity_},
            {"bytes", bytes_},
            {"packets", packets_},
            {"tlast", last_count_},
            {"tuser", user_count_},
            {"writer_stall_ps", writer_stall_.value()},
            {"reader_stall_ps", reader_stall_.value()}};
}

}  // namespace stereovp
