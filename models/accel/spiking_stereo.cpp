// spiking_stereo: the cooperative spiking stereo network (seeds/004) as an
// event-driven block. ap_start latches WIDTH/HEIGHT and the network registers,
// then the block merges s_axis_left and s_axis_right in aer::sort_events order
// (time, left before right at equal times), runs each event through
// kernels::SpikingStereo and writes its disparity events on m_axis, END with
// TLAST once both inputs ended, then ap_done.
//
// Speed: no SystemC wait per event. Input is taken a packet at a time, each
// event's issue time computed from its beat's arrival and the pipeline
// (SpikingStereoTiming), and the block waits only to take the next input
// packet (no earlier than it would have consumed the one before, so the
// input FIFO's back-pressure holds) and to send the outputs gathered so far,
// one packet, when their last word leaves the pipeline.
#include <algorithm>
#include <deque>
#include <limits>
#include <optional>
#include <stdexcept>

#include "models/accel/hls_block_registry.h"
#include "models/accel/spiking_stereo_timing.h"
#include "models/kernels/spiking_stereo.h"
#include "stereovp/model/spiking_stereo.h"

namespace stereovp {

namespace {

namespace sr = regs::spiking_stereo;

// The kernel's word layout is the one the catalog gives firmware (soc.h SNN_AER_*).
static_assert(kernels::aer::kXShift == sr::aer_x_shift && kernels::aer::kYShift == sr::aer_y_shift &&
              kernels::aer::kDShift == sr::aer_d_shift && kernels::aer::kPolarityShift == sr::aer_polarity_shift &&
              kernels::aer::kControlShift == sr::aer_control_shift && kernels::aer::kCoordMask == sr::aer_coord_mask &&
              kernels::aer::kDMask == sr::aer_d_mask);
static_assert(kernels::aer::kKindEnd == sr::aer_kind_end && kernels::aer::kKindTick == sr::aer_kind_tick);
namespace aer = kernels::aer;
using sc_core::sc_time;
using sc_core::sc_time_stamp;

constexpr uint64_t kNever = std::numeric_limits<uint64_t>::max();

// The counters the report gives for the last run and for all runs (the ones
// the block's registers hold).
nlohmann::json counter_fields(const kernels::SpikingStereoCounters& c) {
    return {{"events", c.events},
            {"dropped", c.dropped},
            {"cd_spikes", c.cd_spikes},
            {"dd_spikes", c.dd_spikes},
            {"outputs", c.outputs}};
}

class SpikingStereoBlock : public StreamBlock {
public:
    using Model = model::spiking_stereo::Model;

    SpikingStereoBlock(const std::string& name, const Model::Params& p)
        : StreamBlock(name.c_str(), hls_block_spec<Model>(p)), cfg_(p), resources_(Model::resources(p)) {
        for (uint32_t r : {sr::CD_WEIGHT::offset, sr::CD_THRESHOLD::offset, sr::DD_THRESHOLD::offset, sr::W_EXC::offset,
                           sr::W_INH::offset, sr::W_REC::offset, sr::FILTER_US::offset})
            watch_parameter(r);
        // The catalog placed the state: its neuron_state memory is in BRAM when counted.
        in_bram_ = !resources_.line_buffers.empty() && resources_.line_buffers[0].count > 0;
        timing_.lanes = unsigned(p.lanes);
        timing_.state_in_ddr = !in_bram_;
        timing_.state_port_bytes = unsigned(p.state_port_width) / 8;
        timing_.neuron_bytes = unsigned(p.potential_bits + 34 + 7) / 8;
    }

    nlohmann::json report() const override;
    std::vector<std::string> activity() const override;

private:
    // One input stream: its words not yet processed, with when each crossed
    // the link, and what is known of its future from the words already taken.
    struct Input {
        AxiStreamChannel* channel = nullptr;
        aer::Eye eye = aer::Eye::left;
        std::deque<std::pair<uint64_t, sc_time>> words;
        bool ended = false;
        uint64_t end_time = 0;      // END's time stamp
        uint64_t bound = 0;         // no later event is before this time (the last event or TICK)
        sc_time bound_arrival;      // when the word that set `bound` (or END) arrived
        sc_time consumed;           // when the block took its last word
        // The time from which no event of this stream can come (END: never).
        uint64_t next_time() const;
    };

    // StreamBlock's line hooks: never called, run() replaces its line loop.
    void begin_frame(int, int) override {}
    void process_line(const std::vector<const uint8_t*>&) override {}
    void end_frame() override {}
    void run() override;
    bool latch(kernels::SpikingStereoParams& p);
    void drain_controls(Input& in);
    void fetch(Input& in);
    void process(Input& in, Input& other);
    void flush(bool last);
    void count_registers();

    Model::Params cfg_;
    catalog::Resources resources_;
    SpikingStereoTiming timing_;
    bool in_bram_ = true;
    std::optional<kernels::SpikingStereo> net_;
    Input left_, right_;
    sc_time free_;  // the issue stage is free from then on
    std::vector<aer::DisparityEvent> produced_;
    std::vector<uint64_t> out_words_;
    sc_time out_first_, out_last_;  // when the first and last gathered output leave the pipeline
    uint64_t end_stamp_ = 0;
    const Input* waiting_ = nullptr;
    bool writing_ = false;
    bool seen_input_ = false;
    // Statistics of all runs, and of the last.
    uint64_t runs_ = 0, cycles_ = 0;
    sc_time busy_, stall_in_, stall_out_, run_start_, first_in_, last_done_;
    kernels::SpikingStereoCounters last_;
    kernels::SpikingStereoCounters total_;
    int width_ = 0, height_ = 0;
};

uint64_t SpikingStereoBlock::Input::next_time() const {
    if (!words.empty()) return aer::word_time(words.front().first);
    return ended ? kNever : bound;
}

bool SpikingStereoBlock::latch(kernels::SpikingStereoParams& p) {
    const uint32_t w = regs().get(sr::WIDTH::offset), h = regs().get(sr::HEIGHT::offset);
    auto reg = [this](uint32_t offset) { return int(regs().get(offset)); };
    p.width = int(w);
    p.height = int(h);
    p.max_disparity = cfg_.max_disparity;
    p.tau_c_ps = std::int64_t(cfg_.tau_c);
    p.tau_d_ps = std::int64_t(cfg_.tau_d);
    p.radius = cfg_.radius;
    p.potential_bits = cfg_.potential_bits;
    p.cd_weight = reg(sr::CD_WEIGHT::offset);
    p.cd_threshold = reg(sr::CD_THRESHOLD::offset);
    p.dd_threshold = reg(sr::DD_THRESHOLD::offset);
    p.w_exc = reg(sr::W_EXC::offset);
    p.w_inh = reg(sr::W_INH::offset);
    p.w_rec = reg(sr::W_REC::offset);
    p.filter_window_ps = std::int64_t(regs().get(sr::FILTER_US::offset)) * 1000000;
    const std::string at = std::string(name()) + " refused ap_start at " + sc_time_stamp().to_string() + ": ";
    if (w == 0 || h == 0 || w > unsigned(cfg_.max_width) || h > unsigned(cfg_.max_height)) {
        warn(at + "WIDTH " + std::to_string(w) + " x HEIGHT " + std::to_string(h) + " is outside 1.." +
             std::to_string(cfg_.max_width) + " x 1.." + std::to_string(cfg_.max_height) +
             " (its max_width x max_height); the run is skipped and ap_done set at once");
        return false;
    }
    try {
        p.validate();
    } catch (const std::invalid_argument& e) {
        warn(at + "CD_WEIGHT " + std::to_string(p.cd_weight) + ", CD_THRESHOLD " + std::to_string(p.cd_threshold) +
             ", DD_THRESHOLD " + std::to_string(p.dd_threshold) + " (" + e.what() +
             "); the run is skipped and ap_done set at once");
        return false;
    }
    return true;
}

void SpikingStereoBlock::run() {
    begin_run();
    kernels::SpikingStereoParams p;
    if (!latch(p)) return reject_start();
    width_ = p.width;
    height_ = p.height;
    net_.emplace(p);
    run_start_ = sc_time_stamp();
    free_ = run_start_;
    first_in_ = sc_time();
    seen_input_ = false;
    cycles_ = 0;
    left_ = Input{};
    right_ = Input{};
    left_.channel = channel_of("s_axis_left");
    right_.channel = channel_of("s_axis_right");
    right_.eye = aer::Eye::right;
    left_.consumed = right_.consumed = run_start_;
    for (;;) {
        drain_controls(left_);
        drain_controls(right_);
        const bool left_empty = left_.words.empty(), right_empty = right_.words.empty();
        if (left_empty && right_empty && left_.ended && right_.ended) break;
        // aer::sort_events' order: a left event goes when no right event can
        // come before it, a right one when no left event can come at or before it.
        if (!left_empty && left_.next_time() <= right_.next_time()) {
            process(left_, right_);
        } else if (!right_empty && right_.next_time() < left_.next_time()) {
            process(right_, left_);
        } else {
            // Neither can go: a stream whose next word decides it has none yet
            // (both: the one known least far, whose words come first).
            const bool need_left = left_empty && !left_.ended, need_right = right_empty && !right_.ended;
            fetch(need_left && (!need_right || left_.bound <= right_.bound) ? left_ : right_);
        }
    }
    input_done();
    end_stamp_ = std::max(left_.end_time, right_.end_time);
    flush(true);
    const sc_time done = free_ + period() * double(params().depth);
    if (done > sc_time_stamp()) sc_core::wait(done - sc_time_stamp());
    last_ = net_->counters();
    total_.add(last_);
    count_registers();
    ++runs_;
    last_done_ = sc_time_stamp();
    end_run();
}

// TICKs only raise what is known of the stream; END closes it.
void SpikingStereoBlock::drain_controls(Input& in) {
    while (!in.words.empty()) {
        const auto [word, arrival] = in.words.front();
        const aer::WordKind kind = aer::word_kind(word);
        if (kind == aer::WordKind::event) return;
        in.words.pop_front();
        in.consumed = std::max(in.consumed, arrival);
        in.bound_arrival = arrival;
        if (kind == aer::WordKind::tick) {
            in.bound = std::max<uint64_t>(in.bound, aer::word_time(word));
            continue;
        }
        in.ended = true;
        in.end_time = aer::word_time(word);
        in.words.clear();  // nothing after END belongs to this run
    }
}

// The next packet of `in`: taken once the block has used the words before it
// (the FIFO stays full until then); the outputs gathered so far go out first.
void SpikingStereoBlock::fetch(Input& in) {
    flush(false);
    if (!in.channel) {  // an unconnected input: no events, ended
        in.ended = true;
        return;
    }
    if (in.consumed > sc_time_stamp()) sc_core::wait(in.consumed - sc_time_stamp());
    StreamPacket packet;
    BeatTimes times;
    waiting_ = &in;
    in.channel->read_beats(packet, times);
    waiting_ = nullptr;
    const std::vector<uint64_t> words = aer::from_bytes(packet.data.data(), packet.data.size() & ~std::size_t{7});
    for (std::size_t i = 0; i < words.size(); ++i) in.words.emplace_back(words[i], times.of_byte(i * 8 + 7));
    if (!seen_input_ && !words.empty()) {
        seen_input_ = true;
        first_in_ = times.of_byte(7);
    }
    // TLAST without END (a short stream) ends it too.
    if (packet.last && (words.empty() || aer::word_kind(words.back()) != aer::WordKind::end))
        in.words.emplace_back(aer::end_word(in.bound), times.arrival);
}

// The head event of `in`, allowed by what `other` has shown: it issues when
// the pipeline is free and both words are in; its outputs leave depth cycles
// after its last issue cycle.
void SpikingStereoBlock::process(Input& in, Input& other) {
    const auto [word, arrival] = in.words.front();
    in.words.pop_front();
    const sc_time allowed = other.words.empty() ? other.bound_arrival : other.words.front().second;
    const sc_time start = std::max({free_, arrival, allowed});
    if (start > free_) stall_in_ += start - free_;
    const aer::Event e = aer::word_event(word, in.eye);
    in.bound = e.t_us;
    in.bound_arrival = arrival;
    in.consumed = start;
    produced_.clear();
    const kernels::EventWork work = net_->process(e, produced_);
    const uint64_t c = timing_.cycles(work);
    cycles_ += c;
    busy_ += period() * double(c);
    free_ = start + period() * double(c);
    if (produced_.empty()) return;
    const sc_time leave = free_ + period() * double(params().depth);
    if (out_words_.empty()) out_first_ = leave;
    out_last_ = leave;
    for (const aer::DisparityEvent& d : produced_) out_words_.push_back(aer::disparity_word(d));
}

// The gathered outputs as one packet (with END and TLAST at the end of the run),
// written when the last of them leaves; a blocked write holds the pipeline.
void SpikingStereoBlock::flush(bool last) {
    if (last) {
        if (out_words_.empty()) out_first_ = free_;
        out_last_ = std::max(out_last_, free_ + period() * double(params().depth));
        out_words_.push_back(aer::end_word(end_stamp_));
    }
    if (out_words_.empty()) return;
    AxiStreamChannel* out = channel_of("m_axis");
    if (out_last_ > sc_time_stamp()) sc_core::wait(out_last_ - sc_time_stamp());
    if (out) {
        StreamPacket packet;
        packet.data = aer::to_bytes(out_words_);
        packet.last = last;
        const sc_time before = sc_time_stamp();
        writing_ = true;
        out->write_produced(std::move(packet), out_first_);
        writing_ = false;
        const sc_time stalled = sc_time_stamp() - before;
        stall_out_ += stalled;
        if (stalled > sc_core::SC_ZERO_TIME) free_ = std::max(free_, sc_time_stamp());
    }
    out_words_.clear();
}

void SpikingStereoBlock::count_registers() {
    auto clamp32 = [](uint64_t v) { return uint32_t(std::min<uint64_t>(v, 0xFFFFFFFFu)); };
    regs().set(sr::EVENTS::offset, clamp32(last_.events));
    regs().set(sr::DROPPED::offset, clamp32(last_.dropped));
    regs().set(sr::CD_SPIKES::offset, clamp32(last_.cd_spikes));
    regs().set(sr::DD_SPIKES::offset, clamp32(last_.dd_spikes));
    regs().set(sr::OUTPUTS::offset, clamp32(last_.outputs));
}

std::vector<std::string> SpikingStereoBlock::activity() const {
    std::vector<std::string> out;
    if (waiting_)
        out.push_back(std::string("waiting for events on ") + (waiting_ == &left_ ? "s_axis_left" : "s_axis_right") +
                      (waiting_->channel ? " (stream " + waiting_->channel->name() + ")" : std::string()));
    if (writing_) out.push_back("blocked writing disparity events to m_axis: its reader takes no data");
    return out;
}

nlohmann::json SpikingStereoBlock::report() const {
    const BlockFrameStats& s = frame_stats();
    const catalog::LineBuffer& state = resources_.line_buffers.at(0);
    const uint64_t state_neurons = uint64_t(state.depth), state_bits = state_neurons * uint64_t(state.bits);
    const double clock = double(params().clock_hz);
    // Measured over the last run: its events from the first input word to ap_done.
    const double span_s = last_done_ > first_in_ ? (last_done_ - first_in_).to_seconds() : 0;
    const uint64_t processed = last_.events + last_.dropped;
    const double mean_cycles = processed ? double(cycles_) / double(processed) : 0;
    const uint64_t best = timing_.min_cycles(cfg_.max_disparity);
    nlohmann::json memory = {{"placement", in_bram_ ? "bram" : "ddr"},
                             {"requested", cfg_.state_memory},
                             {"neurons", state_neurons},
                             {"bits_per_neuron", state.bits},
                             {"bits", state_bits},
                             {"bram18k", in_bram_ ? state.bram18k() : 0},
                             {"bram36", in_bram_ ? (state.bram18k() + 1) / 2 : 0},
                             {"bram36_lower_bound", (state_bits + 36863) / 36864},
                             {"ddr_bytes", in_bram_ ? 0 : state_neurons * timing_.neuron_bytes},
                             {"ddr_port_bytes_per_cycle", in_bram_ ? 0 : timing_.state_port_bytes},
                             {"neuron_bytes", timing_.neuron_bytes}};
    nlohmann::json r = {{"kind", "events"},
            {"clock_hz", params().clock_hz},
            {"lanes", timing_.lanes},
            {"depth_cycles", params().depth},
            {"width", width_},
            {"height", height_},
            {"runs", runs_},
            {"running", running()},
            {"rejected_starts", s.rejected_starts},
            {"writes_while_running", s.writes_while_running},
            {"total", counter_fields(total_)},
            {"busy_ps", busy_.value()},
            {"stall_in_ps", stall_in_.value()},
            {"stall_out_ps", stall_out_.value()},
            {"last_run_start_ps", run_start_.value()},
            {"last_first_input_ps", first_in_.value()},
            {"last_done_ps", last_done_.value()},
            {"last_run_cycles", cycles_},
            {"cycles_per_event", mean_cycles},
            {"events_per_s_measured", span_s > 0 ? double(processed) / span_s : 0.0},
            {"events_per_s_bound", mean_cycles > 0 ? clock / mean_cycles : 0.0},
            {"events_per_s_best", clock / double(best)},
            {"state_memory", memory},
            {"bram18k", resources_.bram18k},
            {"resources", resources_.report()}};
    r.update(counter_fields(last_));
    return r;
}

}  // namespace

STEREOVP_REGISTER_HLS_BLOCK(spiking_stereo, SpikingStereoBlock);

}  // namespace stereovp
