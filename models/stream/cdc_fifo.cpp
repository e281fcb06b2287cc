#include "models/stream/cdc_fifo.h"

#include <algorithm>
#include <stdexcept>

namespace stereovp {

CdcFifo::CdcFifo(const Timing& timing) : timing_(timing), pace_ps_(timing.read_period_ps) {
    if (timing_.write_period_ps == 0 || timing_.read_period_ps == 0 || timing_.depth == 0)
        throw std::invalid_argument("cross-clock FIFO: clocks and depth must be non-zero");
}

void CdcFifo::set_read_pace(uint64_t pace_ps) { pace_ps_ = std::max(pace_ps, timing_.read_period_ps); }

// Write pointer register (1 write clock), synchroniser and empty flag (stages + 1
// read clocks), output register (1 read clock).
uint64_t CdcFifo::write_to_read_ps() const {
    return timing_.write_period_ps + (timing_.sync_stages + 2) * timing_.read_period_ps;
}

// Read pointer register (1 read clock), synchroniser and full flag (stages + 1 write clocks).
uint64_t CdcFifo::read_to_write_ps() const {
    return timing_.read_period_ps + (timing_.sync_stages + 1) * timing_.write_period_ps;
}

void CdcFifo::offer(Line line) {
    if (line.pixels.empty()) return;
    Pending p;
    p.line = std::move(line);
    p.kept.reserve(p.line.pixels.size());
    p.arrival.reserve(p.line.pixels.size());
    lines_.push_back(std::move(p));
}

void CdcFifo::read_pixel(uint64_t arrival, uint64_t asked_ps) {
    const uint64_t visible = arrival + write_to_read_ps();
    uint64_t c = std::max(visible, asked_ps);
    if (read_any_) c = std::max(c, chain_ps_ + pace_ps_);
    chain_ps_ = c;
    read_any_ = true;
    frees_.push_back(c + read_to_write_ps());
}

void CdcFifo::decide(Pending& p, bool read, uint64_t asked_ps) {
    const std::size_t k = p.next++;
    const uint64_t a = arrival_ps(p, k);
    while (!frees_.empty() && frees_.front() <= a) {
        frees_.pop_front();
        --fill_;
    }
    if (fill_ >= timing_.depth) {
        if (p.lost++ == 0) p.first_lost_ps = a;
        if (lost_++ == 0) first_loss_ps_ = a;
        return;
    }
    ++fill_;
    ++kept_;
    max_fill_ = std::max(max_fill_, fill_);
    p.kept.push_back(p.line.pixels[k]);
    p.arrival.push_back(a);
    if (read) read_pixel(a, asked_ps);
}

void CdcFifo::report_loss(const Pending& p) {
    if (p.lost && loss_hook_) loss_hook_(p.first_lost_ps, p.lost, lost_);
}

void CdcFifo::settle(uint64_t now_ps) {
    for (auto it = lines_.begin(); it != lines_.end();) {
        Pending& p = *it;
        while (p.next < p.line.pixels.size() && arrival_ps(p, p.next) < now_ps) decide(p, false, 0);
        if (p.next < p.line.pixels.size()) return;  // later lines arrive after this one
        // Decided and nothing kept: the reader never sees it.
        if (p.kept.empty()) {
            report_loss(p);
            it = lines_.erase(it);
            continue;
        }
        ++it;
    }
}

bool CdcFifo::take(uint64_t asked_ps, Delivered& out) {
    settle(asked_ps);
    while (!lines_.empty()) {
        Pending& p = lines_.front();
        // The pixels kept before the reader asked are read from now on, in order.
        for (uint64_t a : p.arrival) read_pixel(a, asked_ps);
        while (p.next < p.line.pixels.size()) decide(p, true, asked_ps);
        report_loss(p);
        if (p.kept.empty()) {
            lines_.pop_front();
            continue;
        }
        const uint64_t w2r = write_to_read_ps();
        out.first_visible_ps = p.arrival.front() + w2r;
        out.last_visible_ps = p.arrival.back() + w2r;
        out.user = p.line.user && p.arrival.front() == p.line.first_ps;
        out.last = p.line.last && p.arrival.back() == arrival_ps(p, p.line.pixels.size() - 1);
        out.pixels = std::move(p.kept);
        lines_.pop_front();
        return true;
    }
    return false;
}

}  // namespace stereovp
