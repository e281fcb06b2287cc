// Same-instant precedence of a StreamBlock's control registers (issue 16 item
// 5): a hardware event and a bus access at one simulated instant end, on
// hardware-first bits, as the generated RTL ends them in one clock cycle
// (tests/gen/test_rtl.py checks the RTL). One simulation per TEST.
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
        b.wr(0, mr::ISR::offset, mr::ISR::AP_DONE::mask);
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

}  // namespace
}  // namespace stereovp
