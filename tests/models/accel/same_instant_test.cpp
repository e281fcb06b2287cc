// Same-instant precedence of a StreamBlock's control registers (issue 16 item
// 5): a hardware event and a bus access at one simulated instant end as the
// generated RTL ends them in one clock cycle (tests/gen/test_rtl.py checks the
// RTL), whichever the simulation executes first. One simulation per TEST.
#include <gtest/gtest.h>

#include <memory>

#include "stereovp/regs/mean_filter.h"
#include "tests/models/accel/accel_bench.h"

namespace stereovp {
namespace {

namespace mr = regs::mean_filter;
using sc_core::sc_time;
using test::Bench;
using test::block_config;
using test::collect;
using test::feed;
using test::texture;

struct Rig {
    std::unique_ptr<StreamBlock> mean = make_hls_block(block_config("mean", "mean_filter", {{"window", 3}}));
    AxiStreamChannel in{"in", 8, 16, 100000000}, out{"out", 8, 16, 100000000};
    Bench bench{"bench", {mean.get()}};
    Rig() {
        mean->connect("s_axis", &in);
        mean->connect("m_axis", &out);
    }
};

// A register write as a loosely-timed initiator issues it: `delay` ahead of the kernel's time.
void write_at(Bench& b, uint32_t offset, uint32_t value, sc_time delay) {
    tlm::tlm_generic_payload t;
    t.set_command(tlm::TLM_WRITE_COMMAND);
    t.set_address(offset);
    t.set_data_ptr(reinterpret_cast<unsigned char*>(&value));
    t.set_data_length(4);
    t.set_streaming_width(4);
    (*b.sockets.at(0))->b_transport(t, delay);
    EXPECT_EQ(t.get_response_status(), tlm::TLM_OK_RESPONSE);
}

// The block's interrupt rising: when, and an event for the bench body a delta later.
struct Rise {
    sc_core::sc_event event;
    sc_time at;
    explicit Rise(StreamBlock& block) {
        block.irq.connect([this](bool level) {
            if (!level) return;
            at = sc_core::sc_time_stamp();
            event.notify(sc_core::SC_ZERO_TIME);
        });
    }
};

TEST(SameInstant, AnIsrBitHardwareSetsIsNotUndoneByAToggleAtItsInstant) {
    Rig rig;
    const kernels::Image8 img = texture(40, 20, 11);
    Rise raised(*rig.mean);
    rig.bench.body = [&](Bench& b) {
        b.wr(0, mr::GIE::offset, 1);
        b.wr(0, mr::IER::offset, mr::IER::AP_DONE::mask);
        b.start(0, 40, 20);
        sc_core::sc_spawn([&] { feed(rig.in, img, 40); });
        sc_core::sc_spawn([&] { collect(rig.out, 40, 20); });
        sc_core::wait(raised.event);  // ap_done's ISR set has run; software toggles ISR.AP_DONE after it
        ASSERT_EQ(sc_core::sc_time_stamp(), raised.at) << "the same instant";
        write_at(b, mr::ISR::offset, mr::ISR::AP_DONE::mask, sc_core::SC_ZERO_TIME);
        EXPECT_EQ(b.rd(0, mr::ISR::offset) & mr::ISR::AP_DONE::mask, mr::ISR::AP_DONE::mask)
            << "hardware first: the toggle acts before the set";
        EXPECT_TRUE(rig.mean->irq.level());
        sc_core::wait(sc_time(1, sc_core::SC_NS));
        b.wr(0, mr::ISR::offset, mr::ISR::AP_DONE::mask);  // a toggle at a later instant acknowledges it
        EXPECT_FALSE(rig.mean->irq.level());
    };
    rig.bench.run();
    EXPECT_EQ(rig.mean->report().at("frames"), 1);
}

// Frame 2 repeats frame 1's timing, so the instant of its ap_ready (where
// hardware clears AP_START) is known before it happens; the write of AP_START
// for frame 3 is issued before it in simulation order, annotated to that instant.
TEST(SameInstant, AnApStartWrittenAsApReadyClearsItStartsTheNextFrame) {
    Rig rig;
    const kernels::Image8 img = texture(40, 20, 12);
    Rise ready(*rig.mean);
    sc_time predicted;
    rig.bench.body = [&](Bench& b) {
        b.wr(0, mr::GIE::offset, 1);
        b.wr(0, mr::IER::offset, mr::IER::AP_READY::mask);
        const sc_time start1 = sc_core::sc_time_stamp();
        b.start(0, 40, 20);
        sc_core::sc_spawn([&] { feed(rig.in, img, 40); });
        sc_core::sc_spawn([&] { collect(rig.out, 40, 20); });
        sc_core::wait(ready.event);
        const sc_time to_ready = ready.at - start1;
        sc_core::wait(sc_time(1, sc_core::SC_US));   // frame 1 drains; the output is collected
        b.wr(0, mr::ISR::offset, mr::ISR::AP_READY::mask);
        const sc_time start2 = sc_core::sc_time_stamp();
        b.wr(0, mr::CTRL::offset, mr::CTRL::AP_START::mask);
        sc_core::sc_spawn([&] {
            feed(rig.in, img, 40);
            feed(rig.in, img, 40);
        });
        sc_core::sc_spawn([&] {
            collect(rig.out, 40, 20);
            collect(rig.out, 40, 20);
        });
        predicted = start2 + to_ready;
        const sc_time ahead(3, sc_core::SC_NS);
        sc_core::wait(predicted - ahead - sc_core::sc_time_stamp());
        write_at(b, mr::CTRL::offset, mr::CTRL::AP_START::mask, ahead);
        sc_core::wait(ready.event);
        ASSERT_EQ(ready.at, predicted) << "frame 2 reached ap_ready at the predicted instant";
        EXPECT_TRUE(b.rd(0, mr::CTRL::offset) & mr::CTRL::AP_START::mask) << "software first: the write stands";
        sc_core::wait(sc_time(20, sc_core::SC_US));
    };
    rig.bench.run();
    EXPECT_EQ(rig.mean->report().at("frames"), 3) << "the start written at ap_ready's instant ran frame 3";
}

}  // namespace
}  // namespace stereovp
