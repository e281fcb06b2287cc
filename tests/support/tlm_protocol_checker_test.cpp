// The protocol checker must catch each kind of broken target, and pass a correct one.
// One simulation per TEST (run in its own process by ctest).
#include "tests/support/tlm_protocol_checker.h"

#include <gtest/gtest.h>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include <algorithm>
#include <array>
#include <cstring>

#include "tests/support/sc_bench.h"

namespace stereovp::test {
namespace {

enum class Bug {
    none,
    no_response,
    moves_address,
    changes_length,
    write_ignores_byte_enables,
    read_writes_disabled_bytes,
    ignores_streaming_width,
    modifies_write_data,
    shortens_delay,
    dmi_null_pointer,
    dmi_range_misses_address,
    dmi_read_only_for_a_write,
};

// 256 bytes of memory with byte enables and streaming done right, unless `bug` says otherwise.
struct Target : sc_core::sc_module {
    tlm_utils::simple_target_socket<Target> socket{"socket"};
    std::array<uint8_t, 256> mem{};
    Bug bug;
    Target(sc_core::sc_module_name n, Bug b) : sc_module(n), bug(b) {
        socket.register_b_transport(this, &Target::b_transport);
        socket.register_transport_dbg(this, &Target::transport_dbg);
        socket.register_get_direct_mem_ptr(this, &Target::get_direct_mem_ptr);
    }
    void b_transport(tlm::tlm_generic_payload& t, sc_core::sc_time& delay) {
        const unsigned len = t.get_data_length(), width = t.get_streaming_width();
        const uint8_t* be = t.get_byte_enable_ptr();
        for (unsigned i = 0; i < len; ++i) {
            const bool on = !be || be[i % t.get_byte_enable_length()] == TLM_BYTE_ENABLED;
            const bool honour = !(t.is_write() ? bug == Bug::write_ignores_byte_enables
                                               : bug == Bug::read_writes_disabled_bytes);
            if (!on && honour) continue;
            const unsigned offset = bug == Bug::ignores_streaming_width ? i : i % width;
            uint8_t& cell = mem[(t.get_address() + offset) % mem.size()];
            if (t.is_write()) cell = t.get_data_ptr()[i];
            else t.get_data_ptr()[i] = cell;
        }
        if (bug != Bug::no_response) t.set_response_status(tlm::TLM_OK_RESPONSE);
        if (bug == Bug::moves_address) t.set_address(t.get_address() + 4);
        if (bug == Bug::changes_length) t.set_data_length(1);
        if (bug == Bug::modifies_write_data && t.is_write()) t.get_data_ptr()[0] ^= 0xFF;
        if (bug == Bug::shortens_delay) delay = sc_core::SC_ZERO_TIME;
    }
    unsigned transport_dbg(tlm::tlm_generic_payload& t) {
        for (unsigned i = 0; i < t.get_data_length(); ++i) t.get_data_ptr()[i] = mem[(t.get_address() + i) % mem.size()];
        return t.get_data_length();
    }
    bool get_direct_mem_ptr(tlm::tlm_generic_payload&, tlm::tlm_dmi& dmi) {
        dmi.set_dmi_ptr(bug == Bug::dmi_null_pointer ? nullptr : mem.data());
        dmi.set_start_address(bug == Bug::dmi_range_misses_address ? 0x80 : 0);
        dmi.set_end_address(mem.size() - 1);
        if (bug == Bug::dmi_read_only_for_a_write) dmi.allow_read();
        else dmi.allow_read_write();
        return true;
    }
};

// Issues one of each kind of transaction the checker knows about.
struct Initiator : sc_core::sc_module {
    SC_HAS_PROCESS(Initiator);
    tlm_utils::simple_initiator_socket<Initiator> socket{"socket"};
    BenchBody body{"initiator"};
    bool stale_response = false;  // an initiator that forgets to reset the response status
    explicit Initiator(sc_core::sc_module_name n) : sc_module(n) { SC_THREAD(run); }

    void transfer(tlm::tlm_command cmd, uint64_t a, uint8_t* data, unsigned len, unsigned width,
                  const uint8_t* be = nullptr, unsigned be_len = 0) {
        tlm::tlm_generic_payload t;
        sc_core::sc_time delay(20, sc_core::SC_NS);  // the initiator's own time ahead of the kernel
        t.set_command(cmd);
        t.set_address(a);
        t.set_data_ptr(data);
        t.set_data_length(len);
        t.set_streaming_width(width);
        t.set_byte_enable_ptr(const_cast<uint8_t*>(be));
        t.set_byte_enable_length(be_len);
        t.set_response_status(stale_response ? tlm::TLM_OK_RESPONSE : tlm::TLM_INCOMPLETE_RESPONSE);
        socket->b_transport(t, delay);
    }
    void run() {
        body.run([&] {
            uint8_t data[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
            const uint8_t every_other[2] = {TLM_BYTE_ENABLED, TLM_BYTE_DISABLED};
            transfer(tlm::TLM_WRITE_COMMAND, 0x10, data, 8, 8);
            transfer(tlm::TLM_WRITE_COMMAND, 0x20, data, 8, 8, every_other, 2);
            uint8_t back[8];
            std::fill(back, back + 8, 0xEE);
            transfer(tlm::TLM_READ_COMMAND, 0x10, back, 8, 8, every_other, 2);
            transfer(tlm::TLM_WRITE_COMMAND, 0x40, data, 16, 4);  // a 4-byte FIFO window
            transfer(tlm::TLM_READ_COMMAND, 0x40, data, 16, 4);
            tlm::tlm_generic_payload t;
            tlm::tlm_dmi dmi;
            t.set_command(tlm::TLM_WRITE_COMMAND);
            t.set_address(0x10);
            socket->get_direct_mem_ptr(t, dmi);
        });
    }
};

struct Bench {
    explicit Bench(Bug bug) : target("target", bug), checker("checker", {true, false}), initiator("initiator") {
        initiator.socket.bind(checker.target_socket);
        checker.initiator_socket.bind(target.socket);
    }
    Target target;
    TlmProtocolChecker checker;
    Initiator initiator;
};

TEST(TlmProtocolChecker, PassesACorrectTarget) {
    Bench b(Bug::none);
    run_bench();
    EXPECT_EQ(b.checker.transactions(), 5u);
    EXPECT_TRUE(b.checker.violations().empty()) << b.checker.violations().front();
    EXPECT_EQ(b.target.mem[0x20], 1);
    EXPECT_EQ(b.target.mem[0x21], 0) << "byte enable off: not written";
    EXPECT_EQ(b.target.mem[0x40], 13) << "the last beat of the 4-byte window";
}

TEST(TlmProtocolChecker, CatchesAnInitiatorThatLeavesAStaleResponse) {
    Bench b(Bug::none);
    b.initiator.stale_response = true;
    run_bench();
    ASSERT_EQ(b.checker.violations().size(), 5u);
    EXPECT_NE(b.checker.violations()[0].find("initiator: response status not TLM_INCOMPLETE_RESPONSE"),
              std::string::npos);
}

struct Case {
    Bug bug;
    const char* name;
    const char* violation;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class BrokenTarget : public ::testing::TestWithParam<Case> {};

TEST_P(BrokenTarget, FailsTheChecker) {
    Bench b(GetParam().bug);
    run_bench();
    const auto& v = b.checker.violations();
    EXPECT_TRUE(std::any_of(v.begin(), v.end(),
                            [](const std::string& s) { return s.find(GetParam().violation) != std::string::npos; }))
        << "expected '" << GetParam().violation << "' among " << v.size() << " violations";
}

INSTANTIATE_TEST_SUITE_P(
    EachBug, BrokenTarget,
    ::testing::Values(Case{Bug::no_response, "no_response", "target: response status not set"},
                      Case{Bug::moves_address, "moves_address", "target: address not restored"},
                      Case{Bug::changes_length, "changes_length", "target: data length changed"},
                      Case{Bug::write_ignores_byte_enables, "write_ignores_byte_enables", "byte enables or streaming width not honoured"},
                      Case{Bug::read_writes_disabled_bytes, "read_writes_disabled_bytes", "whose byte enable is off"},
                      Case{Bug::ignores_streaming_width, "ignores_streaming_width", "not honoured"},
                      Case{Bug::modifies_write_data, "modifies_write_data", "target: write modified the data array"},
                      Case{Bug::shortens_delay, "shortens_delay", "target: annotated delay moved the end earlier"},
                      Case{Bug::dmi_null_pointer, "dmi_null_pointer", "DMI: granted with a null pointer"},
                      Case{Bug::dmi_range_misses_address, "dmi_range_misses_address", "DMI: granted range does not contain the requested address"},
                      Case{Bug::dmi_read_only_for_a_write, "dmi_read_only_for_a_write", "DMI: granted without the requested access"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace stereovp::test
