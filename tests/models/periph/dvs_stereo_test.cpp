// The DVS pair as its readers and a driver see it. Expected words come from an
// independent call of the generator (kernels::rds_events) and aer::event_word;
// expected beat times from the link's rule (one 64-bit beat per cycle, each
// beat when its word is due or the link is free, whichever is later), checked
// word by word against what the readers saw.
#include "models/periph/dvs_stereo.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "models/kernels/stereo_dvs.h"
#include "stereovp/regs/dvs_stereo.h"
#include "tests/support/register_driver.h"
#include "tests/support/sc_bench.h"

namespace stereovp {
namespace {

namespace aer = kernels::aer;
namespace dvs = regs::dvs_stereo;
using sc_core::SC_MS;
using sc_core::SC_NS;
using sc_core::SC_US;
using sc_core::sc_time;
using Driver = test::RegisterDriver;

constexpr std::uint64_t kStreamHz = 200000000;  // 5 ns a beat
constexpr unsigned kDepth = 16;                 // words
const sc_time kBeat(5, SC_NS);

// 64 x 48 dots updated at 10 and 20 ms (100 Hz), 1 M events/s per sensor:
// about 600 flips per eye per update, read out in about 0.6 ms, then idle
// (ticks) until the next update or the end at 30 ms.
model::dvs_stereo::Params params() {
    model::dvs_stereo::Params p;
    p.width = 64;
    p.height = 48;
    p.seed = 7;
    p.duration = 30000000000ull;  // 30 ms
    p.readout_rate = 1000000;
    p.tick = 100000000ull;  // 100 us
    return p;
}

std::vector<aer::Event> expected_events() {
    kernels::RdsParams r;
    r.width = 64;
    r.height = 48;
    r.seed = 7;
    r.duration_ps = 30000000000;
    r.readout_rate = 1000000;
    return kernels::rds_events(r);
}

std::vector<std::uint64_t> eye_events(const std::vector<aer::Event>& all, aer::Eye eye) {
    std::vector<std::uint64_t> words;
    for (const auto& e : all)
        if (e.eye == eye) words.push_back(aer::event_word(e));
    return words;
}

struct Beat {
    std::uint64_t word;
    sc_time at;
    bool last;  // TLAST: the final beat of a packet with `last`
};

// Reads one stream from `from` on until a packet with TLAST, as fast as the link delivers.
struct Reader : sc_core::sc_module {
    SC_HAS_PROCESS(Reader);
    AxiStreamChannel& channel;
    sc_time from;
    std::vector<Beat> beats;
    test::BenchBody body;
    Reader(sc_core::sc_module_name n, AxiStreamChannel& c, sc_time start = sc_time())
        : sc_module(n), channel(c), from(start), body(std::string(n)) {
        SC_THREAD(run);
    }
    void run() {
        body.run([this] {
            if (from > sc_core::SC_ZERO_TIME) sc_core::wait(from);
            for (bool last = false; !last;) {
                StreamPacket p;
                BeatTimes t;
                ASSERT_TRUE(channel.read_beats(p, t));
                const std::vector<std::uint64_t> words = aer::from_bytes(p.data.data(), p.data.size());
                for (std::size_t i = 0; i < words.size(); ++i)
                    beats.push_back({words[i], t.of_byte(8 * i), p.last && i + 1 == words.size()});
                last = p.last;
            }
        });
    }
};

sc_time stamp(sc_time start, std::uint64_t word) { return start + sc_time(double(aer::word_time(word)), SC_US); }

// The stream's events in order, every TICK `tick` after the word before it
// (no gap longer than that), END last with TLAST at the recording's end.
void check_stream(const std::vector<Beat>& beats, const std::vector<std::uint64_t>& events, std::uint64_t end_us) {
    ASSERT_FALSE(beats.empty());
    std::vector<std::uint64_t> got;
    std::uint32_t prev = 0;
    for (std::size_t i = 0; i < beats.size(); ++i) {
        const std::uint64_t w = beats[i].word;
        const aer::WordKind kind = aer::word_kind(w);
        if (kind == aer::WordKind::event) got.push_back(w);
        if (kind == aer::WordKind::tick) {
            EXPECT_EQ(aer::word_time(w), prev + 100) << "word " << i;
        }
        EXPECT_LE(aer::word_time(w) - prev, 100u) << "word " << i << ": a gap without a tick";
        EXPECT_EQ(beats[i].last, i + 1 == beats.size()) << "TLAST only on END";
        prev = aer::word_time(w);
    }
    EXPECT_EQ(got, events);
    EXPECT_EQ(aer::word_kind(beats.back().word), aer::WordKind::end);
    EXPECT_EQ(aer::word_time(beats.back().word), end_us);
}

TEST(DvsStereo, SendsTheGeneratorsWordsAtTheirTimeStampsWithTicksAndEnd) {
    const std::vector<aer::Event> all = expected_events();
    const std::vector<std::uint64_t> left = eye_events(all, aer::Eye::left), right = eye_events(all, aer::Eye::right);
    ASSERT_GT(left.size(), 1000u);
    const model::dvs_stereo::Params p = params();
    DvsStereo source("dvs", p, dvs_recording(p, {}));
    AxiStreamChannel l("l", 64, kDepth, kStreamHz), r("r", 64, kDepth, kStreamHz);
    source.connect(&l, &r);
    Reader rl("rl", l), rr("rr", r);
    const sc_time start(2, SC_US);
    Driver drv("drv", source, [&](Driver& d) {
        EXPECT_EQ(d.rd(dvs::WIDTH::offset), 64u);
        EXPECT_EQ(d.rd(dvs::HEIGHT::offset), 48u);
        EXPECT_EQ(d.rd(dvs::DURATION_US::offset), 30000u);
        EXPECT_EQ(d.rd(dvs::STATUS::offset), 0u);
        sc_core::wait(start);
        d.wr(dvs::CTRL::offset, dvs::CTRL::ENABLE::mask);
        EXPECT_EQ(d.rd(dvs::STATUS::offset), dvs::STATUS::RUNNING::mask);
        // Mid-burst of the first update: the left events stamped by then.
        const std::uint64_t at_us = 10300;
        sc_core::wait(sc_time(double(at_us), SC_US));
        const auto by = std::count_if(all.begin(), all.end(),
                                      [&](const aer::Event& e) { return e.eye == aer::Eye::left && e.t_us <= at_us; });
        EXPECT_EQ(d.rd(dvs::EVENTS_LEFT::offset), std::uint32_t(by));
        sc_core::wait(sc_time(20, SC_MS));
        EXPECT_EQ(d.rd(dvs::STATUS::offset), dvs::STATUS::DONE::mask);
        EXPECT_EQ(d.rd(dvs::EVENTS_LEFT::offset), left.size());
        EXPECT_EQ(d.rd(dvs::EVENTS_RIGHT::offset), right.size());
        EXPECT_EQ(d.rd(dvs::STALLS::offset), 0u);
    });
    test::run_bench(sc_time(100, SC_MS));
    check_stream(rl.beats, left, 30000);
    check_stream(rr.beats, right, 30000);
    // A reader that keeps up sees each word one beat after it is due, or one
    // beat after the word before it when several share a microsecond.
    for (const auto* beats : {&rl.beats, &rr.beats}) {
        sc_time free;
        for (std::size_t i = 0; i < beats->size(); ++i) {
            const sc_time want = std::max(stamp(start, (*beats)[i].word), free) + kBeat;
            ASSERT_EQ((*beats)[i].at, want) << "word " << i;
            free = want;
        }
    }
    const nlohmann::json rep = source.report();
    EXPECT_EQ(rep["left"]["events_sent"], left.size());
    EXPECT_EQ(rep["right"]["recorded_events"], right.size());
    EXPECT_EQ(rep["stalls"], 0u);
    EXPECT_GT(rep["left"]["ticks_sent"].get<std::uint64_t>(), 250u);  // ~29 ms idle / 100 us
}

TEST(DvsStereo, AReaderThatStopsStallsTheSensorWithoutChangingItsTimeStamps) {
    const std::vector<aer::Event> all = expected_events();
    const std::vector<std::uint64_t> left = eye_events(all, aer::Eye::left);
    const model::dvs_stereo::Params p = params();
    DvsStereo source("dvs", p, dvs_recording(p, {}));
    AxiStreamChannel l("l", 64, kDepth, kStreamHz), r("r", 64, kDepth, kStreamHz);
    source.connect(&l, &r);
    // The left reader starts 15 ms after the enable (at 0), after the first
    // update's read-out; the right one keeps up.
    const sc_time resume(15, SC_MS);
    Reader rl("rl", l, resume), rr("rr", r);
    const auto before = std::count_if(all.begin(), all.end(),
                                      [](const aer::Event& e) { return e.eye == aer::Eye::left && e.t_us < 15000; });
    Driver drv("drv", source, [&](Driver& d) {
        d.wr(dvs::CTRL::offset, dvs::CTRL::ENABLE::mask);
        sc_core::wait(resume - sc_time(1, SC_US));
        // The FIFO filled with ticks long before the update: every event of it is held back.
        EXPECT_EQ(d.rd(dvs::EVENTS_LEFT::offset), 0u);
        EXPECT_EQ(d.rd(dvs::STALLS::offset), std::uint32_t(before));
        sc_core::wait(sc_time(30, SC_MS));
        // And those the backlog delayed after the reader came back.
        EXPECT_GE(d.rd(dvs::STALLS::offset), std::uint32_t(before));
        EXPECT_EQ(d.rd(dvs::EVENTS_LEFT::offset), left.size());
        EXPECT_TRUE(d.rd(dvs::STATUS::offset) & dvs::STATUS::DONE::mask);
    });
    test::run_bench(sc_time(100, SC_MS));
    check_stream(rl.beats, left, 30000);
    sc_time prev;
    for (std::size_t i = 0; i < rl.beats.size(); ++i) {
        EXPECT_GE(rl.beats[i].at, stamp(sc_time(), rl.beats[i].word) + kBeat) << "word " << i;
        EXPECT_GE(rl.beats[i].at, prev + kBeat) << "word " << i;
        prev = rl.beats[i].at;
    }
    // Caught up by the next update (20 ms): on time again.
    for (const Beat& b : rl.beats)
        if (aer::word_time(b.word) >= 20000 && aer::word_kind(b.word) == aer::WordKind::tick) {
            EXPECT_EQ(b.at, stamp(sc_time(), b.word) + kBeat);
        }
    const nlohmann::json rep = source.report();
    EXPECT_EQ(rep["right"]["stalls"], 0u);
    // The first event that waited was due at 10 ms at the earliest, and
    // entered once the reader came back and the backlog before it crossed,
    // one beat a word.
    const auto backlog = std::count_if(rl.beats.begin(), rl.beats.end(),
                                       [](const Beat& b) { return aer::word_time(b.word) < 15000; });
    EXPECT_GT(rep["max_stall_delay_ps"].get<std::uint64_t>(), (resume - sc_time(11, SC_MS)).value());
    EXPECT_LE(rep["max_stall_delay_ps"].get<std::uint64_t>(),
              (resume - sc_time(10, SC_MS) + kBeat * double(backlog)).value());
}

TEST(DvsStereo, EnableZeroSendsEndAtOnce) {
    const std::vector<aer::Event> all = expected_events();
    const model::dvs_stereo::Params p = params();
    DvsStereo source("dvs", p, dvs_recording(p, {}));
    AxiStreamChannel l("l", 64, kDepth, kStreamHz), r("r", 64, kDepth, kStreamHz);
    source.connect(&l, &r);
    Reader rl("rl", l), rr("rr", r);
    const std::uint64_t stop_us = 10200;  // inside the first update's read-out
    Driver drv("drv", source, [&](Driver& d) {
        d.wr(dvs::CTRL::offset, dvs::CTRL::ENABLE::mask);
        sc_core::wait(sc_time(double(stop_us), SC_US));
        d.wr(dvs::CTRL::offset, 0);
        sc_core::wait(sc_time(1, SC_US));
        EXPECT_EQ(d.rd(dvs::STATUS::offset), dvs::STATUS::DONE::mask);
    });
    test::run_bench(sc_time(100, SC_MS));
    std::vector<aer::Event> sent;
    std::copy_if(all.begin(), all.end(), std::back_inserter(sent), [&](const aer::Event& e) { return e.t_us <= stop_us; });
    ASSERT_LT(sent.size(), all.size());
    check_stream(rl.beats, eye_events(sent, aer::Eye::left), stop_us);
    check_stream(rr.beats, eye_events(sent, aer::Eye::right), stop_us);
    // END crosses one beat after the stop, or after the word before it.
    for (const auto* beats : {&rl.beats, &rr.beats})
        EXPECT_EQ(beats->back().at, std::max(sc_time(double(stop_us), SC_US), (*beats)[beats->size() - 2].at) + kBeat);
}

}  // namespace
}  // namespace stereovp
