#pragma once
#include <algorithm>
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

/// @brief When each beat of a packet crossed its link: evenly spread over
/// (begin, arrival], the last at `arrival`, or each at its own time in
/// `each` (a packet of words sent at their own time stamps, write_timed()).
struct BeatTimes {
    sc_core::sc_time begin, arrival;
    uint64_t beats = 1;
    unsigned width_bytes = 1;
    std::vector<sc_core::sc_time> each;  ///< per beat; empty: evenly spread
    /// When the beat holding byte `index` of the packet had crossed.
    sc_core::sc_time of_byte(std::size_t index) const {
        const uint64_t beat = std::min<uint64_t>(index / width_bytes, beats - 1);
        if (!each.empty()) return each[beat];
        return begin + (arrival - begin) * (double(beat + 1) / double(beats));
    }
};

/// @brief The writer of a link that cannot be held back (a camera): the link
/// asks it for the next packet when its reader asks, so the writer can decide
/// what a full FIFO lost from when the reader wanted its data (CdcFifo).
class PulledSource {
public:
    /// The next packet for a reader that asked at `asked`, with the times its
    /// beats became visible to the reader; false if none is ready yet.
    virtual bool pull(sc_core::sc_time asked, StreamPacket& packet, BeatTimes& times) = 0;

protected:
    ~PulledSource() = default;
};

/// @brief An AXI4-Stream link with a FIFO of `depth` beats of `width_bits`
/// between one writer and one reader, at packet granularity.
///
/// The link moves at most one beat per cycle of `clock_hz`, the slower of its
/// two ends' clocks: a packet of n beats takes n cycles on the wire, after the
/// packet before it, and its beats reach the reader as they cross: read()
/// returns the packet when its last beat has, read_beats() when its first has,
/// with the time of every beat. The FIFO bounds what a writer may put ahead of
/// the link: write() blocks while the packet does not fit, read() while the
/// FIFO is empty. A packet longer than the whole FIFO is admitted into an empty FIFO,
/// since on the wire it would stream through while the reader drains it. The
/// time each side spends blocked is its stall time.
class AxiStreamChannel {
public:
    /// Checked after every wake-up: true aborts the blocking call (channel reset).
    using Cancelled = std::function<bool()>;

    AxiStreamChannel(std::string name, unsigned width_bits, unsigned depth_beats, uint64_t clock_hz);
    AxiStreamChannel(const AxiStreamChannel&) = delete;
    AxiStreamChannel& operator=(const AxiStreamChannel&) = delete;

    /// From an SC_THREAD: a packet whose beats are all ready now (a DMA burst).
    /// Returns false (packet not queued) if cancelled.
    bool write(StreamPacket&& packet, const sc_core::sc_event* wake = nullptr, const Cancelled& cancelled = {});
    /// From an SC_THREAD: a packet the writer produced beat by beat since
    /// `first_beat` (an image line leaving a pipeline); its beats use the link
    /// from then on, so a link as fast as the writer adds no time.
    void write_produced(StreamPacket&& packet, sc_core::sc_time first_beat);
    /// From an SC_THREAD: a packet whose beat i the writer offered at
    /// `offered[i]` (not decreasing, none after now): a writer batching
    /// irregularly timed words (AER events) into one packet. Each beat crosses
    /// one cycle after the later of its offer and the beat before it, so a
    /// reader sees the times it would have seen word by word. If the packet
    /// has to wait for room, its beats are offered when it is admitted instead.
    /// Returns false (packet not queued) if cancelled.
    bool write_timed(StreamPacket&& packet, const std::vector<sc_core::sc_time>& offered,
                     const sc_core::sc_event* wake = nullptr, const Cancelled& cancelled = {});
    /// From an SC_THREAD: the next packet once its last beat has crossed.
    /// Returns false (nothing taken) if cancelled.
    bool read(StreamPacket& packet, const sc_core::sc_event* wake = nullptr, const Cancelled& cancelled = {});
    /// From an SC_THREAD: the next packet once its first beat has crossed, and
    /// when each of its beats does, for a reader that uses part of a packet
    /// (an image line ending inside a DMA burst) without waiting for the rest.
    bool read_beats(StreamPacket& packet, BeatTimes& times, const sc_core::sc_event* wake = nullptr,
                    const Cancelled& cancelled = {});

    /// Without blocking (a cycle-driven reader such as a Verilated block): the
    /// next packet if its first beat has crossed by `by`, with its beat times.
    bool poll(StreamPacket& packet, BeatTimes& times, sc_core::sc_time by);

    const std::string& name() const { return name_; }
    unsigned width_bytes() const { return width_bytes_; }
    uint64_t clock_hz() const { return clock_hz_; }
    /// Packets come from `source` instead of write() (the link is its
    /// cross-clock FIFO); source_ready() wakes a reader waiting for one.
    void set_source(PulledSource* source) { source_ = source; }
    void source_ready() { written_.notify(sc_core::SC_ZERO_TIME); }
    /// The reader's own rate, one beat per `pace` at most (its II x period;
    /// zero: not given), what a pulled source's FIFO drains at on its read
    /// clock (the link's own clock is the slower end's, here the writer's).
    void set_reader_pace(sc_core::sc_time pace) { reader_pace_ = pace; }
    sc_core::sc_time reader_pace() const { return reader_pace_; }

    /// Time on the wire: the busy fraction of the link is busy_time() / elapsed.
    sc_core::sc_time busy_time() const { return busy_; }
    uint64_t capacity_bytes() const { return capacity_; }
    uint64_t bytes_held() const { return held_; }
    uint64_t bytes_transferred() const { return bytes_; }
    uint64_t packets() const { return packets_; }
    sc_core::sc_time writer_stall() const { return writer_stall_; }
    sc_core::sc_time reader_stall() const { return reader_stall_; }
    nlohmann::json report() const;
    /// FIFO fill in bytes as a counter of the trace (null: none).
    void set_trace(class TraceRecorder* trace);

private:
    void trace_fill();
    struct Entry {
        StreamPacket packet;
        BeatTimes times;
    };
    bool take(StreamPacket& packet, BeatTimes& times, bool whole, const sc_core::sc_event* wake,
              const Cancelled& cancelled);
    void pop_front(StreamPacket& packet, BeatTimes& times);
    bool fits(const StreamPacket& p) const { return queue_.empty() || held_ + p.data.size() <= capacity_; }
    bool admit(StreamPacket& packet, const sc_core::sc_event* wake, const Cancelled& cancelled);
    void enqueue(StreamPacket&& packet, sc_core::sc_time first_beat);
    void push(StreamPacket&& packet, const BeatTimes& times, sc_core::sc_time on_wire);
    // Asks the source for a packet if none is queued.
    void pull(sc_core::sc_time asked);

    std::string name_;
    unsigned width_bytes_;
    uint64_t capacity_;
    uint64_t clock_hz_;
    sc_core::sc_time period_;
    sc_core::sc_time wire_free_;  ///< the link is busy with earlier packets until then
    sc_core::sc_time busy_;
    std::deque<Entry> queue_;
    uint64_t held_ = 0;
    uint64_t bytes_ = 0;
    uint64_t packets_ = 0;
    uint64_t last_count_ = 0;
    uint64_t user_count_ = 0;
    sc_core::sc_time writer_stall_;
    sc_core::sc_time reader_stall_;
    sc_core::sc_event written_;
    sc_core::sc_event read_;
    class TraceRecorder* trace_ = nullptr;
    unsigned trace_pid_ = 0;
    PulledSource* source_ = nullptr;
    sc_core::sc_time reader_pace_;
};

}  // namespace stereovp
