#pragma once
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <systemc>

namespace stereovp {

/// @brief A run of AXI-Stream beats moved as one unit (a DMA burst, an image line).
struct StreamPacket {
    std::vector<uint8_t> data;
    bool last = false;  ///< TLAST on the final beat
    bool user = false;  ///< TUSER on the first beat (start of frame in AXI4-Stream video)
};

/// @brief An AXI4-Stream FIFO of `depth` beats of `width_bits` between one
/// writer and one reader, at packet granularity.
///
/// Both sides block: write() while the packet does not fit, read() while the
/// FIFO is empty. A packet longer than the whole FIFO is admitted into an empty
/// FIFO, since on the wire it would stream through while the reader drains it.
/// The time each side spends blocked is its stall time.
class AxiStreamChannel {
public:
    /// Checked after every wake-up: true aborts the blocking call (channel reset).
    using Cancelled = std::function<bool()>;

    AxiStreamChannel(std::string name, unsigned width_bits, unsigned depth_beats);
    AxiStreamChannel(const AxiStreamChannel&) = delete;
    AxiStreamChannel& operator=(const AxiStreamChannel&) = delete;

    /// From an SC_THREAD. Returns false (packet not queued) if cancelled.
    bool write(StreamPacket&& packet, const sc_core::sc_event* wake = nullptr, const Cancelled& cancelled = {});
    /// From an SC_THREAD. Returns false (nothing taken) if cancelled.
    bool read(StreamPacket& packet, const sc_core::sc_event* wake = nullptr, const Cancelled& cancelled = {});

    const std::string& name() const { return name_; }
    unsigned width_bytes() const { return width_bytes_; }
    uint64_t capacity_bytes() const { return capacity_; }
    uint64_t bytes_held() const { return held_; }
    uint64_t bytes_transferred() const { return bytes_; }
    uint64_t packets() const { return packets_; }
    sc_core::sc_time writer_stall() const { return writer_stall_; }
    sc_core::sc_time reader_stall() const { return reader_stall_; }
    nlohmann::json report() const;

private:
    bool fits(const StreamPacket& p) const { return queue_.empty() || held_ + p.data.size() <= capacity_; }

    std::string name_;
    unsigned width_bytes_;
    uint64_t capacity_;
    std::deque<StreamPacket> queue_;
    uint64_t held_ = 0;
    uint64_t bytes_ = 0;
    uint64_t packets_ = 0;
    uint64_t last_count_ = 0;
    uint64_t user_count_ = 0;
    sc_core::sc_time writer_stall_;
    sc_core::sc_time reader_stall_;
    sc_core::sc_event written_;
    sc_core::sc_event read_;
};

}  // namespace stereovp
