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
    AxiStreamChannel ch("s", 64, 16);  // 16 beats of 8 bytes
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
    EXPECT_EQ(ch.writer_stall(), sc_time(12, SC_US)) << "10 us for the first read, 1 + 1 us until the FIFO is empty";
    EXPECT_EQ(fourth_written, sc_time(12, SC_US));
    EXPECT_EQ(ch.reader_stall(), sc_core::SC_ZERO_TIME);
    EXPECT_EQ(ch.bytes_transferred(), 704u);
    EXPECT_EQ(ch.report()["tlast"], 1);
}

TEST(AxiStream, EmptyFifoStallsTheReaderAndCancelWakesIt) {
    AxiStreamChannel ch("s", 32, 4);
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
    EXPECT_EQ(ch.reader_stall(), sc_time(10, SC_US));
    EXPECT_EQ(ch.writer_stall(), sc_core::SC_ZERO_TIME);
}

}  // namespace
}  // namespace stereovp
