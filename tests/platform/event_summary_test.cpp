// The stderr line of an event block: its figures as the report has them, and
// nothing for a frame block or an event block that never ran.
#include <gtest/gtest.h>

#include "platform/event_summary.h"

namespace stereovp {
namespace {

nlohmann::json event_block(uint64_t runs, const char* placement) {
    // 1,000 events at 4 cycles each on a 100 MHz clock: a 25 M events/s bound.
    return {{"kind", "events"}, {"runs", runs}, {"events", 1000}, {"dropped", 3}, {"outputs", 70},
            {"events_per_s_measured", 24.5e6}, {"events_per_s_bound", 100e6 / 4}, {"cycles_per_event", 4.0},
            {"clock_hz", 100000000}, {"lanes", 8},
            {"state_memory", {{"placement", placement}, {"bram36", 128}, {"ddr_bytes", 20370000}, {"bits", 4339200}}}};
}

TEST(EventSummary, OneLinePerEventBlockThatRan) {
    const nlohmann::json components = {{"snn", event_block(1, "bram")}, {"idle", event_block(0, "bram")},
                                       {"mean", {{"frames", 3}}}, {"ddr", nlohmann::json::array()}};
    EXPECT_EQ(event_summary(components),
              "snn: 1000 events (3 dropped) -> 70 disparity events; 24.50 M events/s measured; bound 25.00 M events/s "
              "(4.00 cycles/event at 100 MHz, 8 lanes); state 4.3 Mbit in 128 BRAM36\n");
    EXPECT_NE(event_summary({{"snn", event_block(2, "ddr")}}).find("state 4.3 Mbit in 20.4 MB of DDR"), std::string::npos);
    EXPECT_EQ(event_summary({{"mean", {{"frames", 3}}}}), "");
}

}  // namespace
}  // namespace stereovp
