// The cross-clock FIFO behind a source that cannot be held back (a camera),
// pixel by pixel: which pixels it keeps and when its reader sees them.
#pragma once
#include <cstdint>
#include <deque>
#include <functional>
#include <vector>

namespace stereovp {

/// @brief A Gray-pointer asynchronous FIFO of `depth` words written once per
/// write-clock cycle by a source without back-pressure.
///
/// A pixel arriving at `a` is kept if the write side sees fewer than `depth`
/// words in use, else lost. Both sides learn of the other late, as
/// gen/templates/stereovp_axis_async_fifo.v.j2 does: the reader sees a word
/// write_to_read() after its write (the write pointer's register, the
/// synchroniser's flops in read clocks, the empty flag's register, the output
/// register); the writer sees a word freed read_to_write() after its read (the
/// read pointer's register, the synchroniser in write clocks, the full flag's
/// register). The reader takes at most one pixel per `pace`: kept pixel k is
/// read at c_k = max(c_(k-1) + pace, a_k + write_to_read, asked), `asked`
/// being when the reader asked for its line.
///
/// Lines are decided in order and lazily: a line's pixels when the reader
/// asks for it (then its reads follow from the formula), and any pixel that
/// arrived before `now` when settle(now) is called: a reader that has not
/// asked for a line before now has read none of it, and one asking from now
/// on reads after those pixels arrived, so their fate is already fixed. `now`
/// must be a time every reader has reached (the simulation's, not a core's
/// local time ahead of it). So the model is exact at pixel level without an
/// event per pixel.
class CdcFifo {
public:
    struct Timing {
        uint64_t write_period_ps = 0;
        uint64_t read_period_ps = 0;
        unsigned sync_stages = 2;
        uint64_t depth = 0;
    };
    /// One line from the source: pixel k arrives at first_ps + k x write period.
    struct Line {
        std::vector<uint8_t> pixels;
        uint64_t first_ps = 0;
        bool user = false;  ///< TUSER on pixel 0 (start of frame)
        bool last = false;  ///< TLAST on the last pixel (end of frame)
    };
    /// What the reader gets of a line: the kept pixels, the first and last
    /// visible at its side at these times (evenly spaced when nothing was lost).
    struct Delivered {
        std::vector<uint8_t> pixels;
        uint64_t first_visible_ps = 0, last_visible_ps = 0;
        bool user = false, last = false;
    };
    /// Called for each line with a loss, when it is decided: the arrival of its
    /// first lost pixel, the pixels lost in the line and the total so far.
    using LossHook = std::function<void(uint64_t at_ps, uint64_t in_line, uint64_t total)>;

    explicit CdcFifo(const Timing& timing);

    /// The reader's own rate (its II x its clock period); never faster than
    /// one word per read clock.
    void set_read_pace(uint64_t pace_ps);
    void set_loss_hook(LossHook hook) { loss_hook_ = std::move(hook); }

    /// Queues a line (its pixels arrive from first_ps on, after every earlier line's).
    void offer(Line line);
    /// Decides every pixel that arrived before now_ps.
    void settle(uint64_t now_ps);
    /// The reader asks for its next line at asked_ps: false if no line with a
    /// kept pixel has been offered (ask again once one is).
    bool take(uint64_t asked_ps, Delivered& out);

    uint64_t write_to_read_ps() const;
    uint64_t read_to_write_ps() const;
    uint64_t depth() const { return timing_.depth; }
    uint64_t lost() const { return lost_; }
    uint64_t kept() const { return kept_; }
    /// The most words the write side saw in use: the smallest depth that
    /// would have lost nothing with these reads.
    uint64_t max_fill() const { return max_fill_; }
    /// The arrival of the first lost pixel (0: none lost).
    uint64_t first_loss_ps() const { return first_loss_ps_; }

private:
    struct Pending {
        Line line;
        std::size_t next = 0;         // pixels decided so far
        std::vector<uint8_t> kept;    // their kept pixels
        std::vector<uint64_t> arrival;
        uint64_t lost = 0, first_lost_ps = 0;
    };
    uint64_t arrival_ps(const Pending& p, std::size_t k) const { return p.line.first_ps + k * timing_.write_period_ps; }
    // Decides pixel `next` of p; `read` says the reader has asked for p (its reads are known).
    void decide(Pending& p, bool read, uint64_t asked_ps);
    void read_pixel(uint64_t arrival, uint64_t asked_ps);
    void report_loss(const Pending& p);

    Timing timing_;
    uint64_t pace_ps_;
    std::deque<Pending> lines_;    // offered, not yet taken
    std::deque<uint64_t> frees_;   // when the writer sees each read word free, ascending
    uint64_t fill_ = 0;            // words the writer sees in use
    uint64_t chain_ps_ = 0;        // when the last pixel taken was read
    bool read_any_ = false;
    uint64_t lost_ = 0, kept_ = 0, max_fill_ = 0, first_loss_ps_ = 0;
    uint64_t visible_first_ = 0, visible_last_ = 0;  // of the line being taken
    LossHook loss_hook_;
};

}  // namespace stereovp
