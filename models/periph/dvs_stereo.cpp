#include "models/periph/dvs_stereo.h"

#include <algorithm>

#include "models/common/register_access.h"
#include "models/common/trace_recorder.h"
#include "stereovp/regs/dvs_stereo.h"

namespace stereovp {

using sc_core::sc_time;
using sc_core::sc_time_stamp;
namespace aer = kernels::aer;
namespace dvs = regs::dvs_stereo;

namespace {
constexpr std::uint64_t kPsPerUs = 1000000;
// Without ticks a packet still spans at most this: a reader sees its words no
// later than that after they were due.
constexpr std::uint64_t kUntickedWindowUs = 100;
// The packet size of an eye whose stream is not connected (nothing holds it back).
constexpr std::size_t kUnconnectedPacket = 1024;
}  // namespace

DvsEyeWords dvs_eye_words(const aer::Recording& r, aer::Eye eye, std::uint64_t duration_us, std::uint64_t tick_us) {
    DvsEyeWords out;
    std::uint64_t last = 0;  // the time of the eye's last word (the enable before the first)
    auto idle_until = [&](std::uint64_t t) {
        if (!tick_us) return;
        for (; last + tick_us < t; last += tick_us) {
            out.words.push_back(aer::tick_word(last + tick_us));
            out.due_us.push_back(last + tick_us);
        }
    };
    for (const aer::Event& e : r.events) {
        if (e.eye != eye) continue;
        idle_until(e.t_us);
        out.words.push_back(aer::event_word(e));
        out.due_us.push_back(e.t_us);
        last = e.t_us;
    }
    idle_until(duration_us);
    out.words.push_back(aer::end_word(duration_us));
    out.due_us.push_back(duration_us);
    return out;
}

DvsStereo::DvsStereo(sc_core::sc_module_name name, const model::dvs_stereo::Params& params, DvsRecording recording)
    : sc_module(name),
      target_socket("target_socket"),
      params_(params),
      rec_(std::move(recording)),
      regs_(this->name(), dvs::registers, dvs::reserved) {
    const std::uint64_t tick_us = params_.tick / kPsPerUs;
    sides_[0].name = "left";
    sides_[1].name = "right";
    sides_[0].count_reg = dvs::EVENTS_LEFT::offset;
    sides_[1].count_reg = dvs::EVENTS_RIGHT::offset;
    for (int k = 0; k < 2; ++k) {
        Side& s = sides_[k];
        s.words = dvs_eye_words(rec_.recording, aer::Eye(k), rec_.duration_us, tick_us);
        s.event_words = std::uint64_t(std::count_if(rec_.recording.events.begin(), rec_.recording.events.end(),
                                                    [k](const aer::Event& e) { return e.eye == aer::Eye(k); }));
        regs_.on_read_view(s.count_reg, [this, &s](uint32_t) {
            regs_.set(s.count_reg, uint32_t(events_by(s, sc_time_stamp() + access_delay_)));
        });
    }
    target_socket.register_b_transport(this, &DvsStereo::b_transport);
    target_socket.register_transport_dbg(this, &DvsStereo::transport_dbg);
    regs_.set_instant_source([this] { return (sc_time_stamp() + access_delay_).value(); });
    regs_.set(dvs::WIDTH::offset, unsigned(rec_.recording.width));
    regs_.set(dvs::HEIGHT::offset, unsigned(rec_.recording.height));
    regs_.set(dvs::DURATION_US::offset, uint32_t(rec_.duration_us));
    regs_.on_read_view(dvs::STALLS::offset, [this](uint32_t) {
        const sc_time t = sc_time_stamp() + access_delay_;
        regs_.set(dvs::STALLS::offset, uint32_t(stalls_by(sides_[0], t) + stalls_by(sides_[1], t)));
    });
    regs_.on_write(dvs::CTRL::offset, [this](uint32_t, uint32_t, uint32_t) {
        const bool on = regs_.get(dvs::CTRL::offset) & dvs::CTRL::ENABLE::mask;
        if (on && !enabled_) {
            // The recording's time 0 is the write, at the access's annotated time.
            start_ = sc_time_stamp() + access_delay_;
            ++run_;
            enabled_ = true;
            regs_.clear_bits(dvs::STATUS::offset, dvs::STATUS::DONE::mask);
            regs_.set_bits(dvs::STATUS::offset, dvs::STATUS::RUNNING::mask);
            enable_.notify(access_delay_);
        } else if (!on && enabled_) {
            // A core's access may be ahead of the simulation by its quantum: the stop is at its time.
            enabled_ = false;
            stop_at_ = sc_time_stamp() + access_delay_;
            stop_.notify(access_delay_);
        }
    });
    SC_THREAD(left_thread);
    SC_THREAD(right_thread);
}

void DvsStereo::connect(AxiStreamChannel* left, AxiStreamChannel* right) {
    sides_[0].channel = left;
    sides_[1].channel = right;
}

void DvsStereo::set_trace(TraceRecorder* trace) {
    trace_ = trace;
    if (!trace_) return;
    trace_pid_ = trace_->process(name());
    for (Side& s : sides_) trace_->counter(trace_pid_, std::string(s.name) + " events sent", sc_time(), 0);
}

void DvsStereo::b_transport(tlm::tlm_generic_payload& trans, sc_time& delay) {
    access_delay_ = delay;
    serve_register_access(regs_, trans);
    access_delay_ = sc_core::SC_ZERO_TIME;
}

unsigned DvsStereo::transport_dbg(tlm::tlm_generic_payload& trans) { return serve_register_debug(regs_, trans); }

sc_time DvsStereo::due(const Side& s, std::size_t i) const {
    return start_ + sc_time::from_value(s.words.due_us[i] * kPsPerUs);
}

// Up to the stream's depth of words, due within one window of the first.
std::size_t DvsStereo::packet_end(const Side& s) const {
    const std::size_t cap =
        s.channel ? std::max<std::size_t>(1, s.channel->capacity_bytes() / s.channel->width_bytes()) : kUnconnectedPacket;
    const std::uint64_t window = params_.tick ? params_.tick / kPsPerUs : kUntickedWindowUs;
    const std::size_t n = s.words.words.size();
    const std::uint64_t limit = s.words.due_us[s.next] + window;
    std::size_t j = s.next + 1;
    while (j < n && j - s.next < cap && s.words.due_us[j] < limit) ++j;
    return j;
}

// Events sent by `t`: those of the packets written, and of the packet being
// waited for, the ones already due (a packet waiting for room has sent none).
std::uint64_t DvsStereo::events_by(const Side& s, sc_time t) const {
    std::uint64_t n = s.events;
    if (!s.waiting) return n;
    for (std::size_t i = s.next; i < s.pending_end && due(s, i) <= t; ++i)
        n += aer::word_kind(s.words.words[i]) == aer::WordKind::event;
    return n;
}

// Stalls by `t`: those counted, and while a side has waited for room since
// before `t`, every event of it due by then (none of them can enter).
std::uint64_t DvsStereo::stalls_by(const Side& s, sc_time t) const {
    std::uint64_t n = s.stalls;
    if (!s.blocked || t <= s.blocked_since) return n;
    for (std::size_t i = s.next; i < s.words.words.size() && due(s, i) <= t; ++i)
        n += aer::word_kind(s.words.words[i]) == aer::WordKind::event;
    return n;
}

void DvsStereo::run(Side& s) {
    const std::size_t k = std::size_t(&s - sides_);
    for (;;) {
        while (!enabled_ || side_run_[k] == run_) sc_core::wait(enable_);
        side_run_[k] = run_;
        s.next = 0;
        s.events = s.ticks = s.stalls = s.packets = 0;
        s.max_delay = sc_core::SC_ZERO_TIME;
        s.ended = false;
        while (!s.ended) send(s);
        update_status();
    }
}

void DvsStereo::send(Side& s) {
    const std::size_t j = packet_end(s);
    s.pending_end = j;
    s.waiting = true;
    if (!stopped() && sc_time_stamp() < due(s, j - 1)) sc_core::wait(due(s, j - 1) - sc_time_stamp(), stop_);
    s.waiting = false;
    std::size_t k = j;
    if (stopped())  // only the words due by now were read out
        while (k > s.next && due(s, k - 1) > sc_time_stamp()) --k;
    if (k > s.next) {
        const bool has_end = k == s.words.words.size();
        std::vector<std::uint64_t> words(s.words.words.begin() + std::ptrdiff_t(s.next),
                                         s.words.words.begin() + std::ptrdiff_t(k));
        // A writer still behind its schedule after a stall (here after the
        // packet's last word was due) offers its late words now.
        const sc_time asked = sc_time_stamp();
        const bool late = asked > due(s, j - 1);
        std::vector<sc_time> offered;
        offered.reserve(words.size());
        for (std::size_t i = s.next; i < k; ++i) offered.push_back(late ? std::max(due(s, i), asked) : due(s, i));
        StreamPacket p;
        p.data = aer::to_bytes(words);
        p.last = has_end;
        // An event stalls when it enters its stream after it was due: its packet
        // waits for room (a zero-time wait, for the reader to take the packet
        // before it in the same instant, is none), or it is late already.
        std::uint64_t events = 0, late_events = 0;
        std::size_t first_event = k;
        for (std::size_t i = s.next; i < k; ++i) {
            if (aer::word_kind(s.words.words[i]) != aer::WordKind::event) continue;
            ++events;
            first_event = std::min(first_event, i);
            late_events += late && due(s, i) < asked;
        }
        const std::uint64_t ticks = words.size() - events - has_end;
        s.blocked = true;
        s.blocked_since = asked;
        const bool sent = !s.channel || s.channel->write_timed(std::move(p), offered, &stop_, [this] { return stopped(); });
        s.blocked = false;
        const std::uint64_t stalled = sc_time_stamp() > asked ? events : late_events;
        s.stalls += stalled;
        if (stalled) s.max_delay = std::max(s.max_delay, sc_time_stamp() - due(s, first_event));
        if (!sent) {
            end(s);  // stopped while the stream was full: this packet is not sent
            return;
        }
        s.events += events;
        s.ticks += ticks;
        ++s.packets;
        s.next = k;
        if (trace_ && events)  // a packet of ticks changes no count
            trace_->counter(trace_pid_, std::string(s.name) + " events sent", sc_time_stamp(), double(s.events));
        if (has_end) {
            s.ended = true;
            return;
        }
    }
    if (stopped()) end(s);
}

// END at the stop, after the words sent; it waits for room like any word.
void DvsStereo::end(Side& s) {
    const std::uint64_t t_us = (sc_time_stamp() - start_).value() / kPsPerUs;
    if (s.channel) {
        StreamPacket p;
        p.data = aer::to_bytes({aer::end_word(t_us)});
        p.last = true;
        s.channel->write_timed(std::move(p), {sc_time_stamp()});
    }
    s.ended = true;
}

void DvsStereo::update_status() {
    if (!sides_[0].ended || !sides_[1].ended) return;
    regs_.clear_bits(dvs::STATUS::offset, dvs::STATUS::RUNNING::mask);
    regs_.set_bits(dvs::STATUS::offset, dvs::STATUS::DONE::mask);
}

nlohmann::json DvsStereo::report() const {
    const double seconds = double(rec_.duration_us) * 1e-6;
    nlohmann::json j = {{"width", rec_.recording.width},
                        {"height", rec_.recording.height},
                        {"duration_us", rec_.duration_us},
                        {"tick_ps", params_.tick},
                        {"has_ground_truth", rec_.recording.has_ground_truth},
                        {"scene", rec_.scene}};
    std::uint64_t stalls = 0;
    sc_time max_delay;
    for (const Side& s : sides_) {
        j[s.name] = {{"recorded_events", s.event_words},
                     {"rate_events_per_s", seconds > 0 ? double(s.event_words) / seconds : 0.0},
                     {"events_sent", s.events},
                     {"ticks_sent", s.ticks},
                     {"packets", s.packets},
                     {"stalls", s.stalls},
                     {"max_stall_delay_ps", s.max_delay.value()},
                     {"ended", s.ended}};
        stalls += s.stalls;
        max_delay = std::max(max_delay, s.max_delay);
    }
    j["stalls"] = stalls;
    j["max_stall_delay_ps"] = max_delay.value();
    return j;
}

std::vector<std::string> DvsStereo::activity() const {
    std::vector<std::string> out;
    for (const Side& s : sides_)
        if (side_run_[&s - sides_] && !s.ended)
            out.push_back(std::string(s.name) + " stream: " + std::to_string(s.events) + " of " +
                          std::to_string(s.event_words) + " events sent" +
                          (s.blocked ? ", waiting for room on the stream" : ""));
    return out;
}

}  // namespace stereovp
