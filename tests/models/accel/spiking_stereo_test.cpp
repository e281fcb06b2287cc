// The spiking_stereo block: a random-dot recording fed as AER words on two
// streams (in packets of different sizes, with TICKs) gives the kernel's own
// run's disparity events bit for bit, its counter registers equal the
// kernel's counters, and its run takes the cycles of every event's work
// (computed here from the kernel's EventWork) times the period, plus the
// pipeline depth; with the state in DDR each event takes at least its state
// bytes over the port; ap_done raises the interrupt; bad programming is
// rejected at once.
#include <gtest/gtest.h>

#include <algorithm>

#include "models/kernels/spiking_stereo.h"
#include "models/kernels/stereo_dvs.h"
#include "stereovp/model/spiking_stereo.h"
#include "tests/models/accel/accel_bench.h"

namespace stereovp {
namespace {

namespace sr = regs::spiking_stereo;
namespace aer = kernels::aer;
using sc_core::sc_time;

constexpr int kWidth = 40, kHeight = 30;
constexpr int kSensorWidth = 38;  // the recording's last two columns fall outside: DROPPED

std::vector<aer::Event> recording() {
    kernels::RdsParams rp;
    rp.width = kWidth;
    rp.height = kHeight;
    rp.duration_ps = 50000000000;  // 0.05 s: 5 updates
    return kernels::rds_events(rp);
}

// One eye's words: its events, a TICK at every 97th event's time (no earlier
// event follows), END at the last time.
std::vector<uint64_t> eye_words(const std::vector<aer::Event>& events, aer::Eye eye) {
    std::vector<uint64_t> words;
    uint64_t t = 0;
    int n = 0;
    for (const aer::Event& e : events) {
        if (e.eye != eye) continue;
        words.push_back(aer::event_word(e));
        t = e.t_us;
        if (++n % 97 == 0) words.push_back(aer::tick_word(t));
    }
    words.push_back(aer::end_word(t + 1));
    return words;
}

void feed_words(AxiStreamChannel& ch, const std::vector<uint64_t>& words, std::size_t per_packet) {
    for (std::size_t at = 0; at < words.size(); at += per_packet) {
        StreamPacket p;
        p.data = aer::to_bytes({words.begin() + long(at), words.begin() + long(std::min(words.size(), at + per_packet))});
        p.last = at + per_packet >= words.size();
        ch.write(std::move(p));
    }
}

// Disparity events up to END, which must come with TLAST and nothing after it.
std::vector<aer::DisparityEvent> collect_events(AxiStreamChannel& ch, bool& framing_ok) {
    std::vector<aer::DisparityEvent> out;
    framing_ok = true;
    for (;;) {
        StreamPacket p;
        ch.read(p);
        const std::vector<uint64_t> words = aer::from_bytes(p.data.data(), p.data.size());
        for (std::size_t i = 0; i < words.size(); ++i) {
            if (aer::word_kind(words[i]) == aer::WordKind::event) {
                out.push_back(aer::word_disparity(words[i]));
                continue;
            }
            framing_ok = framing_ok && aer::word_kind(words[i]) == aer::WordKind::end && i + 1 == words.size() && p.last;
            return out;
        }
        if (p.last) {
            framing_ok = false;
            return out;
        }
    }
}

uint64_t ceil_div(uint64_t a, uint64_t b) { return (a + b - 1) / b; }

// The documented cycles of one event (models/accel/README.md), written out
// here: lanes neurons a cycle per phase, at least one; in DDR, at least every
// update's neuron read and written and a DD spike's two CD reads over the port.
uint64_t event_cycles(const kernels::EventWork& w, unsigned lanes, unsigned ddr_port_bytes, unsigned neuron_bytes) {
    uint64_t c = std::max<uint64_t>(1, ceil_div(w.cd_updates, lanes) + ceil_div(w.dd_updates, lanes) +
                                           ceil_div(w.dd_inhibited, lanes));
    if (ddr_port_bytes) {
        const uint64_t accesses = 2 * (uint64_t(w.cd_updates) + w.dd_updates + w.dd_inhibited) + 2 * w.dd_spikes;
        c = std::max(c, ceil_div(accesses * neuron_bytes, ddr_port_bytes));
    }
    return c;
}

struct Rig {
    std::unique_ptr<StreamBlock> block;
    // FIFOs that hold a whole recording: the streams never hold the block back,
    // so its time is its own work's.
    AxiStreamChannel left{"l", 64, 1 << 16, test::kStreamClock}, right{"r", 64, 1 << 16, test::kStreamClock},
        out{"o", 64, 1 << 16, test::kStreamClock};
    std::vector<std::string> warnings;
    explicit Rig(nlohmann::json cfg) {
        cfg.update({{"max_width", 64}, {"max_height", 32}});
        block = make_hls_block(test::block_config("snn", "spiking_stereo", cfg));
        block->connect("s_axis_left", &left);
        block->connect("s_axis_right", &right);
        block->connect("m_axis", &out);
        block->set_warning_sink([this](const std::string& w) { warnings.push_back(w); });
    }
};

struct Expected {
    std::vector<aer::DisparityEvent> events;
    kernels::SpikingStereoCounters counters;
    uint64_t cycles = 0;
};

Expected expected(const kernels::SpikingStereoParams& p, std::vector<aer::Event> events, unsigned lanes,
                  unsigned ddr_port_bytes) {
    Expected x;
    x.events = kernels::run_spiking_stereo(p, events, &x.counters);
    aer::sort_events(events);
    kernels::SpikingStereo net(p);
    std::vector<aer::DisparityEvent> out;
    const unsigned neuron_bytes = unsigned(net.neuron_bits() + 7) / 8;
    for (const aer::Event& e : events) x.cycles += event_cycles(net.process(e, out), lanes, ddr_port_bytes, neuron_bytes);
    return x;
}

void run_recording(const nlohmann::json& cfg, unsigned lanes, unsigned ddr_port_bytes, uint32_t filter_us) {
    Rig rig(cfg);
    test::Bench bench("bench", {rig.block.get()});
    const std::vector<aer::Event> events = recording();
    kernels::SpikingStereoParams p;
    p.width = kSensorWidth;
    p.height = kHeight;
    p.filter_window_ps = int64_t(filter_us) * 1000000;
    const Expected x = expected(p, events, lanes, ddr_port_bytes);
    ASSERT_GT(x.events.size(), 50u) << "a recording that exercises the network";
    const std::vector<uint64_t> lw = eye_words(events, aer::Eye::left), rw = eye_words(events, aer::Eye::right);
    std::vector<aer::DisparityEvent> got;
    bool framing = false, ran = false;
    uint32_t counts[5] = {};
    bench.body = [&](test::Bench& b) {
        b.wr(0, sr::FILTER_US::offset, filter_us);
        b.wr(0, sr::GIE::offset, sr::GIE::ENABLE::mask);
        b.wr(0, sr::IER::offset, sr::IER::AP_DONE::mask);
        b.start(0, kSensorWidth, kHeight);
        EXPECT_FALSE(rig.block->irq.level());
        sc_core::sc_spawn([&] { feed_words(rig.left, lw, 50); });
        sc_core::sc_spawn([&] { feed_words(rig.right, rw, 77); });
        got = collect_events(rig.out, framing);
        sc_core::wait(sc_time(1, sc_core::SC_US));
        EXPECT_TRUE(b.rd(0, sr::CTRL::offset) & sr::CTRL::AP_DONE::mask);
        EXPECT_TRUE(rig.block->irq.level()) << "ap_done interrupt";
        b.wr(0, sr::ISR::offset, sr::ISR::AP_DONE::mask);
        EXPECT_FALSE(rig.block->irq.level()) << "cleared by the ISR toggle";
        const uint32_t regs[5] = {sr::EVENTS::offset, sr::DROPPED::offset, sr::CD_SPIKES::offset, sr::DD_SPIKES::offset,
                                  sr::OUTPUTS::offset};
        for (int i = 0; i < 5; ++i) counts[i] = b.rd(0, regs[i]);
        ran = true;
    };
    bench.run();
    ASSERT_TRUE(ran);
    EXPECT_TRUE(framing) << "END with TLAST, last";
    ASSERT_EQ(got.size(), x.events.size());
    EXPECT_TRUE(got == x.events) << "bit for bit the kernel's disparity events";
    EXPECT_EQ(counts[0], x.counters.events);
    EXPECT_EQ(counts[1], x.counters.dropped);
    EXPECT_GT(x.counters.dropped, 0u);
    EXPECT_EQ(counts[2], x.counters.cd_spikes);
    EXPECT_EQ(counts[3], x.counters.dd_spikes);
    EXPECT_EQ(counts[4], x.counters.outputs);
    const auto rep = rig.block->report();
    EXPECT_EQ(rep.at("last_run_cycles").get<uint64_t>(), x.cycles);
    model::spiking_stereo::Params mp;
    const sc_time period(10, sc_core::SC_NS);  // the bench's 100 MHz
    const sc_time run = sc_time::from_value(rep.at("last_done_ps").get<uint64_t>() - rep.at("last_first_input_ps").get<uint64_t>());
    EXPECT_EQ(run, period * double(x.cycles + uint64_t(model::spiking_stereo::default_latency(mp))))
        << "the events' cycles and the pipeline depth, from the first word in";
    EXPECT_EQ(rep.at("state_memory").at("placement"), ddr_port_bytes ? "ddr" : "bram");
}

TEST(SpikingStereoBlock, EventsInBramGiveTheKernelsOutputInItsCycles) {
    run_recording({{"state_memory", "bram"}, {"lanes", 8}}, 8, 0, 0);
}

TEST(SpikingStereoBlock, StateInDdrTakesItsBytesOverThePort) {
    run_recording({{"state_memory", "ddr"}, {"lanes", 4}, {"state_port_width", 64}}, 4, 8, 200);
}

TEST(SpikingStereoBlock, AutoPlacesTheStateInBramWhenItFits) {
    // 3 x H x sum_d (W - d) neurons of potential_bits + 34 bits: 64 x 32, D 15
    // is 86,784 neurons (4.3 Mbit) in BRAM; 250 x 250 is 2,910,000 (145.5 Mbit),
    // beyond a ZU9EG's 912 BRAM36 (33.6 Mbit): DDR.
    model::spiking_stereo::Params small, large;
    small.max_width = 64, small.max_height = 32;
    const auto rs = model::spiking_stereo::resources(small), rl = model::spiking_stereo::resources(large);
    EXPECT_EQ(rs.line_buffers.at(0).depth, 3 * 32 * (16 * 64 - 15 * 16 / 2));
    EXPECT_EQ(rs.line_buffers.at(0).count, 1);
    EXPECT_GT(rs.bram18k, 0);
    EXPECT_EQ(rl.line_buffers.at(0).depth, 3 * 250 * (16 * 250 - 15 * 16 / 2));
    EXPECT_EQ(rl.line_buffers.at(0).count, 0);
    EXPECT_EQ(rl.bram18k, 0);
}

TEST(SpikingStereoBlock, BadProgrammingIsRejectedAtOnce) {
    Rig rig(nlohmann::json{});
    test::Bench bench("bench", {rig.block.get()});
    bool ran = false;
    bench.body = [&](test::Bench& b) {
        EXPECT_EQ(b.rd(0, sr::CD_WEIGHT::offset), 256u);
        EXPECT_EQ(b.rd(0, sr::CD_THRESHOLD::offset), 320u);
        b.wr(0, sr::CD_THRESHOLD::offset, 600);  // above 2 x CD_WEIGHT: one event would fire a CD
        b.start(0, kWidth, kHeight);
        sc_core::wait(sc_time(100, sc_core::SC_NS));
        EXPECT_TRUE(b.rd(0, sr::CTRL::offset) & sr::CTRL::AP_DONE::mask) << "rejected: done at once";
        b.wr(0, sr::CD_THRESHOLD::offset, 320);
        b.start(0, 65, kHeight);  // above max_width 64
        sc_core::wait(sc_time(100, sc_core::SC_NS));
        EXPECT_TRUE(b.rd(0, sr::CTRL::offset) & sr::CTRL::AP_DONE::mask);
        ran = true;
    };
    bench.run();
    ASSERT_TRUE(ran);
    EXPECT_EQ(rig.block->report().at("rejected_starts"), 2);
    EXPECT_EQ(rig.block->report().at("runs"), 0);
    ASSERT_EQ(rig.warnings.size(), 2u);
    EXPECT_NE(rig.warnings[0].find("CD_THRESHOLD 600"), std::string::npos) << rig.warnings[0];
    EXPECT_NE(rig.warnings[1].find("WIDTH 65"), std::string::npos) << rig.warnings[1];
    EXPECT_TRUE(rig.left.packets() == 0 && rig.right.packets() == 0);
}

}  // namespace
}  // namespace stereovp
