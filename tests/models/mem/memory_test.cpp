// Memory through the TLM protocol checker (memory semantics on): plain reads
// and writes, refused byte enables and streaming, range errors, DMI.
#include "models/mem/memory.h"

#include <gtest/gtest.h>
#include <tlm_utils/simple_initiator_socket.h>

#include <functional>

#include "tests/support/sc_bench.h"
#include "tests/support/tlm_protocol_checker.h"

namespace stereovp {
namespace {

constexpr uint64_t kSize = 64 << 10;

struct Bench : sc_core::sc_module {
    SC_HAS_PROCESS(Bench);
    Memory memory{"memory", kSize, sc_core::sc_time(10, sc_core::SC_NS)};
    test::TlmProtocolChecker checker{"checker", {true, true}};
    tlm_utils::simple_initiator_socket<Bench> socket{"socket"};
    test::BenchBody completion{"memory test body"};
    std::function<void(Bench&)> body;
    Bench(sc_core::sc_module_name n, std::function<void(Bench&)> b) : sc_module(n), body(std::move(b)) {
        socket.bind(checker.target_socket);
        checker.initiator_socket.bind(memory.target_socket);
        SC_THREAD(run);
    }
    void run() {
        completion.run([this] { body(*this); });
    }
    tlm::tlm_response_status transfer(bool write, uint64_t a, uint8_t* data, unsigned len, unsigned width,
                                      uint8_t* be = nullptr, unsigned be_len = 0) {
        tlm::tlm_generic_payload t;
        sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
        t.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
        t.set_address(a);
        t.set_data_ptr(data);
        t.set_data_length(len);
        t.set_streaming_width(width);
        t.set_byte_enable_ptr(be);
        t.set_byte_enable_length(be_len);
        t.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
        socket->b_transport(t, delay);
        EXPECT_EQ(delay, sc_core::sc_time(10, sc_core::SC_NS)) << "the access latency";
        return t.get_response_status();
    }
};

void run(std::function<void(Bench&)> body) {
    Bench bench("bench", std::move(body));
    test::run_bench();
    EXPECT_TRUE(bench.checker.violations().empty());
}

TEST(Memory, ReadsBackWhatWasWritten) {
    run([](Bench& b) {
        uint8_t data[64], back[64] = {};
        for (int i = 0; i < 64; ++i) data[i] = static_cast<uint8_t>(3 * i + 1);
        EXPECT_EQ(b.transfer(true, 0x100, data, 64, 64), tlm::TLM_OK_RESPONSE);
        EXPECT_EQ(b.transfer(false, 0x100, back, 64, 64), tlm::TLM_OK_RESPONSE);
        EXPECT_TRUE(std::equal(data, data + 64, back));
        EXPECT_EQ(b.memory.data()[0x13F], data[63]);
    });
}

TEST(Memory, RefusesByteEnablesAndStreamingAndOutOfRange) {
    run([](Bench& b) {
        uint8_t data[16] = {9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9};
        uint8_t be[4] = {TLM_BYTE_ENABLED, TLM_BYTE_DISABLED, TLM_BYTE_ENABLED, TLM_BYTE_DISABLED};
        EXPECT_EQ(b.transfer(true, 0x200, data, 4, 4, be, 4), tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
        EXPECT_EQ(b.transfer(true, 0x200, data, 16, 4), tlm::TLM_BURST_ERROR_RESPONSE)
            << "a memory is not a FIFO: streaming is refused, not ignored";
        EXPECT_EQ(b.transfer(false, 0x200, data, 16, 4), tlm::TLM_BURST_ERROR_RESPONSE);
        EXPECT_EQ(b.memory.data()[0x200], 0) << "nothing written";
        EXPECT_EQ(b.transfer(true, kSize - 8, data, 16, 16), tlm::TLM_ADDRESS_ERROR_RESPONSE);
    });
}

TEST(Memory, GrantsDmiToTheWholeMemory) {
    run([](Bench& b) {
        tlm::tlm_generic_payload t;
        tlm::tlm_dmi dmi;
        t.set_command(tlm::TLM_WRITE_COMMAND);
        t.set_address(0x1234);
        ASSERT_TRUE(b.socket->get_direct_mem_ptr(t, dmi));
        EXPECT_EQ(dmi.get_dmi_ptr(), b.memory.data());
        EXPECT_EQ(dmi.get_start_address(), 0u);
        EXPECT_EQ(dmi.get_end_address(), kSize - 1);
        EXPECT_TRUE(dmi.is_read_write_allowed());
    });
}

}  // namespace
}  // namespace stereovp
