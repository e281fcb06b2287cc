// AXI-Stream channel: capacity, blocking on both sides, stall time, TLAST/TUSER.
#include "models/stream/axi_stream.h"

#include <gtest/gtest.h>

#include <functional>

#include "tests/support/sc_bench.h"

namespace stereovp {
namespace {

using sc_core::sc_time;
using sc_core::SC_US;

// One side of a channel: its body runs in a thread; run_bench fails the test if it never finishes.
struct Side : sc_core::sc_module {
    SC_HAS_PROCESS(Side);
    Side(sc_core::sc_module_name n, std::function<void()> body)
        : sc_module(n), completion(std::string(n)), body(std::move(body)) {
        SC_THREAD(run);
    }
    void run() { completion.run(body); }
    test::BenchBody completion;
    std::function<void()> body;
};

StreamPacket packet(std::size_t bytes, bool last = false, bool user = false) {
    StreamPacket p;
    p.data.assign(bytes, static_cast<uint8_t>(bytes));
    p.last = last;
    p.user = user;
    return p;
}

TEST(AxiStream, FullFifoStallsTheWriterUntilTheReaderDrains) {
    AxiStreamChannel ch("s", 64, 16, 1000000000);  // 16 beats of 8 bytes; a beat per ns
    EXPECT_EQ(ch.capacity_bytes(), 128u);
    sc_time fourth_written;
    Side writer("w", [&] {
        ch.write(packet(64, false, true));
        ch.write(packet(64));
        ch.write(packet(64));  // does not fit: waits for the reader
        ch.write(packet(512, true));  // longer than the FIFO: admitted once it is empty
        fourth_written = sc_core::sc_time_stamp();
    });
    std::vector<StreamPacket> got;
    Side reader("r", [&] {
        sc_core::wait(sc_time(10, SC_US));
        for (int i = 0; i < 4; ++i) {
            StreamPacket p;
            ch.read(p);
            got.push_back(std::move(p));
            sc_core::wait(sc_time(1, SC_US));
        }
    });
    test::run_bench();
    ASSERT_EQ(got.size(), 4u);
    EXPECT_TRUE(got[0].user);
    EXPECT_TRUE(got[3].last);
    EXPECT_EQ(got[3].data.size(), 512u);
    // The third packet waits for the first read at 10 us, the fourth until the FIFO is empty at 12 us.
    EXPECT_EQ(ch.writer_stall(), sc_time(12, SC_US));
    EXPECT_EQ(fourth_written, sc_time(12, SC_US));
    EXPECT_EQ(ch.reader_stall(), sc_core::SC_ZERO_TIME);
    EXPECT_EQ(ch.bytes_transferred(), 704u);
    EXPECT_EQ(ch.report()["tlast"], 1);
}

TEST(AxiStream, EmptyFifoStallsTheReaderAndCancelWakesIt) {
    AxiStreamChannel ch("s", 32, 4, 1000000000);
    sc_core::sc_event abort;
    bool cancelled = false, second_read = true;
    Side writer("w", [&] {
        sc_core::wait(sc_time(5, SC_US));
        ch.write(packet(16, true));
        sc_core::wait(sc_time(5, SC_US));
        cancelled = true;
        abort.notify();
    });
    Side reader("r", [&] {
        StreamPacket p;
        EXPECT_TRUE(ch.read(p));
        second_read = ch.read(p, &abort, [&] { return cancelled; });
    });
    test::run_bench();
    EXPECT_FALSE(second_read) << "a cancelled read returns without data";
    // The first read waits for the packet (written at 5 us, 4 ns on the wire), the second for the cancel at 10 us.
    EXPECT_EQ(ch.reader_stall(), sc_time(10, SC_US));
    EXPECT_EQ(ch.writer_stall(), sc_core::SC_ZERO_TIME);
}

TEST(AxiStream, LinkCarriesOneBeatPerCycleOfItsClock) {
    // 8 bits at 25 MHz: 25 MB/s, whatever the writer offers.
    AxiStreamChannel ch("s", 8, 16, 25000000);
    const int packets = 10, bytes = 1000;
    sc_time done;
    Side writer("w", [&] {
        for (int i = 0; i < packets; ++i) ch.write(packet(bytes, i == packets - 1));
    });
    Side reader("r", [&] {
        for (int i = 0; i < packets; ++i) {
            StreamPacket p;
            ch.read(p);
        }
        done = sc_core::sc_time_stamp();
    });
    sc_core::sc_start();
    const double expected = double(packets) * bytes / 25e6;  // bytes / (width x clock)
    EXPECT_DOUBLE_EQ(done.to_seconds(), expected);
    EXPECT_EQ(ch.busy_time(), done) << "the link was busy all the time";
    EXPECT_GT(ch.writer_stall(), sc_time(350, SC_US)) << "the 16-byte FIFO holds the writer back";
}

TEST(AxiStream, BeatsProducedAtTheLinkRateArriveWhenTheLastIsProduced) {
    AxiStreamChannel fast("fast", 8, 16, 100000000), slow("slow", 8, 16, 50000000);
    sc_time fast_arrival, slow_arrival;
    Side writer("w", [&] {
        // A 100-pixel line produced at 100 MHz over the last microsecond.
        sc_core::wait(sc_time(5, SC_US));
        fast.write_produced(packet(100), sc_time(4, SC_US));
        slow.write_produced(packet(100), sc_time(4, SC_US));
    });
    Side reader("r", [&] {
        StreamPacket p;
        fast.read(p);
        fast_arrival = sc_core::sc_time_stamp();
        slow.read(p);
        slow_arrival = sc_core::sc_time_stamp();
    });
    sc_core::sc_start();
    EXPECT_EQ(fast_arrival, sc_time(5, SC_US)) << "a link as fast as the writer adds nothing";
    EXPECT_EQ(slow_arrival, sc_time(6, SC_US)) << "at 50 MHz the 100 beats need 2 us from the first";
}

TEST(AxiStream, TimedBeatsCrossACycleAfterTheirOfferOrTheBeatBefore) {
    AxiStreamChannel ch("s", 64, 4, 100000000);  // 4 words; a beat per 10 ns
    const sc_time ns(1, sc_core::SC_NS);
    Side writer("w", [&] {
        sc_core::wait(sc_time(5, SC_US));
        // Offered at 1 us, 1 us (a cycle later) and 3 us: written once the last is due.
        ch.write_timed(packet(24), {sc_time(1, SC_US), sc_time(1, SC_US), sc_time(3, SC_US)});
        // Does not fit beside the first (4 words): offered when admitted, at the reader's take.
        ch.write_timed(packet(16, true), {sc_time(4, SC_US), sc_time(5, SC_US)});
    });
    std::vector<BeatTimes> got;
    Side reader("r", [&] {
        sc_core::wait(sc_time(7, SC_US));
        for (int i = 0; i < 2; ++i) {
            StreamPacket p;
            BeatTimes t;
            ch.read_beats(p, t);
            got.push_back(t);
        }
    });
    test::run_bench();
    ASSERT_EQ(got.size(), 2u);
    EXPECT_EQ(got[0].of_byte(0), sc_time(1, SC_US) + 10 * ns);
    EXPECT_EQ(got[0].of_byte(8), sc_time(1, SC_US) + 20 * ns);
    EXPECT_EQ(got[0].of_byte(16), sc_time(3, SC_US) + 10 * ns);
    EXPECT_EQ(got[1].of_byte(0), sc_time(7, SC_US) + 10 * ns);
    EXPECT_EQ(got[1].of_byte(8), sc_time(7, SC_US) + 20 * ns);
    EXPECT_EQ(got[1].arrival, got[1].of_byte(8));
    EXPECT_GT(ch.writer_stall(), sc_time(1999, sc_core::SC_NS));
}

}  // namespace
}  // namespace stereovp
