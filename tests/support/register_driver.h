#pragma once
// A test's bare-metal driver of one model: a thread that runs the test's checks
// against the model's registers, through the TLM protocol checker.
#include <cstdint>
#include <functional>

#include <gtest/gtest.h>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include "tests/support/register_io.h"
#include "tests/support/sc_bench.h"
#include "tests/support/tlm_protocol_checker.h"

namespace stereovp::test {

struct RegisterDriver : sc_core::sc_module {
    SC_HAS_PROCESS(RegisterDriver);
    tlm_utils::simple_initiator_socket<RegisterDriver> socket{"socket"};
    TlmProtocolChecker checker{"checker"};
    BenchBody body{"driver"};
    std::function<void(RegisterDriver&)> checks;

    /// `target`: any model with a `target_socket`.
    template <typename Target>
    RegisterDriver(sc_core::sc_module_name n, Target& target, std::function<void(RegisterDriver&)> c)
        : sc_module(n), checks(std::move(c)) {
        socket.bind(checker.target_socket);
        checker.initiator_socket.bind(target.target_socket);
        SC_THREAD(run);
    }
    void run() {
        body.run([this] { checks(*this); });
    }
    tlm::tlm_response_status access(bool write, uint64_t a, uint32_t& v) { return register_access(socket, write, a, v); }
    uint32_t rd(uint64_t a) {
        uint32_t v = 0;
        EXPECT_EQ(access(false, a, v), tlm::TLM_OK_RESPONSE);
        return v;
    }
    void wr(uint64_t a, uint32_t v) { EXPECT_EQ(access(true, a, v), tlm::TLM_OK_RESPONSE); }
};

}  // namespace stereovp::test
