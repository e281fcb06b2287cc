// The camera's registers as a driver sees them: frames sent and pixels lost by
// a FIFO nobody reads, counted from the FIFO's depth, and an OVERFLOW flag
// that a write of 1 clears until the next loss.
#include "models/periph/camera_input.h"

#include <gtest/gtest.h>

#include <functional>

#include "stereovp/regs/camera_input.h"
#include "tests/support/register_driver.h"
#include "tests/support/sc_bench.h"

namespace stereovp {
namespace {

namespace cam = regs::camera_input;
using sc_core::sc_time;
using sc_core::SC_US;

using Driver = test::RegisterDriver;

TEST(CameraInput, CountsFramesAndWhatAnUnreadFifoLoses) {
    // 8x4 frames at 10 MHz (100 ns a pixel), 2 clocks and 1 line of blanking:
    // a line every 1 us, a frame every 5 us; a 16-pixel FIFO nobody reads.
    model::camera_input::Params p;
    p.clock = 10000000;
    p.width = 8;
    p.height = 4;
    p.h_blank = 2;
    p.v_blank = 1;
    CameraInput camera("camera", p, {std::vector<uint8_t>(32, 7)});
    AxiStreamChannel fifo("fifo", 8, 16, 10000000);
    camera.connect(&fifo, 100000000);
    EXPECT_EQ(camera.frame_period(), sc_time(5, SC_US));
    Driver drv("drv", camera, [](Driver& d) {
        EXPECT_EQ(d.rd(cam::WIDTH::offset), 8u);
        EXPECT_EQ(d.rd(cam::HEIGHT::offset), 4u);
        d.wr(cam::CTRL::offset, cam::CTRL::ENABLE::mask);
        sc_core::wait(sc_time(3.5, SC_US));  // in frame 0's last line
        EXPECT_TRUE(d.rd(cam::STATUS::offset) & cam::STATUS::RUNNING::mask);
        EXPECT_EQ(d.rd(cam::FRAMES::offset), 0u);
        sc_core::wait(sc_time(1, SC_US));  // 4.5 us: frame 0 sent (its last pixel at 3.8 us)
        EXPECT_EQ(d.rd(cam::FRAMES::offset), 1u);
        // 32 pixels arrived, the FIFO kept 16.
        EXPECT_EQ(d.rd(cam::LOST::offset), 16u);
        EXPECT_TRUE(d.rd(cam::STATUS::offset) & cam::STATUS::OVERFLOW::mask);
        d.wr(cam::STATUS::offset, cam::STATUS::OVERFLOW::mask);
        EXPECT_FALSE(d.rd(cam::STATUS::offset) & cam::STATUS::OVERFLOW::mask) << "w1c until the next loss";
        d.wr(cam::CTRL::offset, 0);  // in the blanking: no further frame
        sc_core::wait(sc_time(10, SC_US));
        EXPECT_EQ(d.rd(cam::FRAMES::offset), 1u);
        EXPECT_EQ(d.rd(cam::LOST::offset), 16u);
        EXPECT_FALSE(d.rd(cam::STATUS::offset) & cam::STATUS::OVERFLOW::mask);
        d.wr(cam::CTRL::offset, cam::CTRL::ENABLE::mask);
        sc_core::wait(sc_time(1, SC_US));  // the first line of the next frame: all lost
        EXPECT_EQ(d.rd(cam::LOST::offset), 16u + 8u);
        EXPECT_TRUE(d.rd(cam::STATUS::offset) & cam::STATUS::OVERFLOW::mask);
        d.wr(cam::CTRL::offset, 0);  // mid-frame: that frame is still sent, whole
    });
    test::run_bench(sc_time(100, SC_US));
    const nlohmann::json r = camera.report();
    EXPECT_EQ(r["frames_sent"], 2u);
    EXPECT_EQ(r["fifo"]["pixels_lost"], 16u + 32u);
    EXPECT_EQ(r["fifo"]["pixels_kept"], 16u);
    EXPECT_EQ(r["fifo"]["max_fill"], 16u);
}

}  // namespace
}  // namespace stereovp
