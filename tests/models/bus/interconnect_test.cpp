// Interconnect timing against closed-form expectations (2% unless stated).
// Each TEST is one SystemC simulation (run in its own process by ctest).
#include "models/bus/interconnect.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "models/bus/router.h"
#include "models/mem/memory.h"
#include "tests/support/sc_bench.h"

namespace stereovp {
namespace {

using sc_core::sc_time;
constexpr uint32_t burst = 4096;

// Issues `count` read bursts of `burst` bytes as fast as its outstanding limit allows.
struct TrafficGenerator : sc_core::sc_module {
    SC_HAS_PROCESS(TrafficGenerator);
    TrafficGenerator(sc_core::sc_module_name n, BusMaster& m, unsigned count, bool write = false)
        : sc_module(n), master(m), count(count), write(write), completion(std::string(n)) {
        master.on_complete([this](uint64_t) { completions.push_back(sc_core::sc_time_stamp()); });
        SC_THREAD(run);
    }
    uint64_t bytes_done_by(sc_time t) const {
        return uint64_t{burst} * std::count_if(completions.begin(), completions.end(), [t](sc_time c) { return c <= t; });
    }
    void run() {
        completion.run([this] {
            for (unsigned i = 0; i < count; ++i) {
                while (!master.can_issue()) wait(master.completed_event());
                master.issue(i, uint64_t{i} * burst, burst, write);
            }
            while (master.in_flight()) wait(master.completed_event());
            finished = sc_core::sc_time_stamp();
        });
    }
    double bytes_per_second() const { return double(count) * burst / finished.to_seconds(); }
    BusMaster& master;
    unsigned count;
    bool write;
    sc_time finished;
    std::vector<sc_time> completions;
    test::BenchBody completion;  // all bursts completed: the timing figures below are meaningful
};

struct Bench {
    explicit Bench(const TargetParams& ddr) : router("router"), memory("ddr", 64 << 20, sc_core::SC_ZERO_TIME), bus(router, sc_time(10, sc_core::SC_US)) {
        router.add_target("ddr.mem", 0, 64 << 20).bind(memory.target_socket);
        bus.add_target("ddr.mem", "ddr", ddr);
    }
    Router router;
    Memory memory;
    Interconnect bus;
};

// 128-bit at 250 MHz: 4 GB/s; a 4 KiB burst is 256 beats.
const PortParams hp{128, 250'000'000, 1, 0};
double seconds(uint64_t cycles, uint64_t hz) { return double(cycles) / double(hz); }

TEST(Interconnect, OneOutstandingBurstPaysEveryStageAndTheLatency) {
    TargetParams ddr{2400e6 * 8 * 0.8, sc_time(60, sc_core::SC_NS), Arbitration::round_robin};
    Bench b(ddr);
    b.bus.add_port("hp0", hp);
    BusMaster& m = b.bus.add_master("gen", "hp0", {64, 250'000'000, 1});
    TrafficGenerator gen("gen", m, 64);
    test::run_bench();
    // Per burst: master interface 512 beats, link 1 + 256 cycles, DDR 4096 B / 15.36 GB/s, 60 ns.
    const double per_burst = seconds(512, 250e6) + seconds(257, 250e6) + burst / ddr.bytes_per_second + 60e-9;
    EXPECT_NEAR(gen.finished.to_seconds(), 64 * per_burst, 0.02 * 64 * per_burst);
    EXPECT_NEAR(gen.bytes_per_second(), burst / per_burst, 0.02 * burst / per_burst);
    EXPECT_EQ(m.stats().wait_total(), sc_core::SC_ZERO_TIME) << "alone, nothing waits";
}

TEST(Interconnect, EnoughOutstandingBurstsRunAtTheSlowestStage) {
    TargetParams ddr{2400e6 * 8 * 0.8, sc_time(60, sc_core::SC_NS), Arbitration::round_robin};
    Bench b(ddr);
    b.bus.add_port("hp0", {64, 250'000'000, 1, 0});  // the link is the bottleneck: 2 GB/s less address cycles
    BusMaster& m = b.bus.add_master("gen", "hp0", {128, 250'000'000, 8});
    TrafficGenerator gen("gen", m, 256);
    test::run_bench();
    const double link = seconds(1 + 512, 250e6);
    const double fill = seconds(256, 250e6) + link + burst / ddr.bytes_per_second + 60e-9;
    const double expected = 255 * link + fill;  // bytes / link bandwidth + latency terms
    EXPECT_NEAR(gen.finished.to_seconds(), expected, 0.02 * expected);
    EXPECT_GT(b.bus.report()["links"]["hp0.read"]["busy_fraction"].get<double>(), 0.97);
}

TEST(Interconnect, DdrBoundMasterGetsBandwidthTimesEfficiency) {
    TargetParams ddr{800e6 * 8 * 0.5, sc_time(50, sc_core::SC_NS), Arbitration::round_robin};  // 3.2 GB/s
    Bench b(ddr);
    b.bus.add_port("hp0", hp);
    BusMaster& m = b.bus.add_master("gen", "hp0", {128, 250'000'000, 8});
    TrafficGenerator gen("gen", m, 256, true);
    test::run_bench();
    const double t_ddr = burst / ddr.bytes_per_second;
    const double expected = 255 * t_ddr + seconds(256, 250e6) + seconds(257, 250e6) + t_ddr + 50e-9;
    EXPECT_NEAR(gen.finished.to_seconds(), expected, 0.02 * expected);
    EXPECT_EQ(m.stats().bytes_written(), 256u * burst);
}

// Two masters on their own ports, each able to do 4 GB/s, into a 4 GB/s DDR.
struct Contention {
    explicit Contention(Arbitration policy, uint64_t fast_clock_hz)
        : bench(TargetParams{1000e6 * 8 * 0.5, sc_time(50, sc_core::SC_NS), policy}) {
        bench.bus.add_port("hp0", {128, 250'000'000, 1, 0});
        bench.bus.add_port("hp1", {128, 250'000'000, 1, 1});
        hi = &bench.bus.add_master("hi", "hp0", {128, fast_clock_hz, 8});
        lo = &bench.bus.add_master("lo", "hp1", {128, 250'000'000, 8});
    }
    Bench bench;
    BusMaster* hi;
    BusMaster* lo;
};

TEST(Interconnect, TwoEqualMastersShareTheDdrRoundRobin) {
    Contention c(Arbitration::round_robin, 250'000'000);
    TrafficGenerator a("a", *c.hi, 512), b("b", *c.lo, 512);
    test::run_bench();
    const double ddr = 4e9;
    EXPECT_NEAR(a.bytes_per_second(), ddr / 2, 0.05 * ddr / 2);
    EXPECT_NEAR(b.bytes_per_second(), ddr / 2, 0.05 * ddr / 2);
    const double sum = 2.0 * 512 * burst / std::max(a.finished, b.finished).to_seconds();
    EXPECT_NEAR(sum, ddr, 0.02 * ddr) << "the DDR stays saturated";
    EXPECT_GT(c.hi->stats().wait_mean(), sc_time(500, sc_core::SC_NS)) << "each waits about one service of the other";
    EXPECT_GT(c.lo->stats().wait_mean(), sc_time(500, sc_core::SC_NS));
    EXPECT_GT(c.bench.bus.report()["targets"]["ddr"]["busy_fraction"].get<double>(), 0.98);
}

TEST(Interconnect, FixedPriorityGivesTheHighPriorityMasterItsDemand) {
    Contention c(Arbitration::priority, 187'500'000);  // hi demands 3 GB/s, more than a fair half
    TrafficGenerator a("a", *c.hi, 512), b("b", *c.lo, 2048);
    test::run_bench();
    const double demand = burst / (seconds(256, 187.5e6));
    EXPECT_NEAR(a.bytes_per_second(), demand, 0.02 * demand);
    // While hi runs, lo gets the rest of the DDR: 1 GB/s.
    const double lo_during = double(b.bytes_done_by(a.finished)) / a.finished.to_seconds();
    EXPECT_NEAR(lo_during, 4e9 - demand, 0.05 * (4e9 - demand));
    EXPECT_LT(c.hi->stats().wait_mean(), c.lo->stats().wait_mean());
}

}  // namespace
}  // namespace stereovp
