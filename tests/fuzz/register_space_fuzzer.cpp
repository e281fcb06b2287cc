// Random MMIO sequences against every register-bearing model of the census
// SoC (UART, GIC-400 distributor and CPU interface, both AXI DMAs, the seven
// HLS blocks), through the bus as the CPU would reach them and through the
// TLM-2.0 protocol checker of the unit benches, with simulated time passing in
// between so DMAs and blocks act on what was written. Each input gets a fresh
// SoC, built by the model registry from the resolved config (loaded once) in
// a SystemC context of its own. A protocol violation aborts with its message,
// so libFuzzer keeps the input.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include "models/common/model_registry.h"
#include "platform/config.h"
#include "platform/platform.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/support/tlm_protocol_checker.h"

namespace {

using sc_core::sc_time;

struct Window {
    uint64_t base, size;
};

nlohmann::json g_config;
std::vector<Window> g_windows;  // register windows, in config order

/// Plays the input as bus operations from a thread: each is a read, a write
/// or a pause of simulated time.
struct Driver : sc_core::sc_module {
    SC_HAS_PROCESS(Driver);
    tlm_utils::simple_initiator_socket<Driver> socket{"socket"};
    stereovp::fuzz::FuzzInput input;
    bool finished = false;

    Driver(sc_core::sc_module_name n, stereovp::fuzz::FuzzInput in) : sc_module(n), input(in) { SC_THREAD(run); }

    // An operation: kind (bits 0-1: 0 read, 1 and 2 write, 3 pause; bits 2-4:
    // access length), then window index, offset and value; or for a pause its
    // length in ns (up to 65 us).
    void run() {
        static const unsigned kLengths[] = {4, 4, 4, 1, 2, 8, 3, 4};
        while (!input.empty()) {
            const uint8_t kind = input.take<uint8_t>();
            if ((kind & 3) == 3) {
                wait(sc_time(double(input.take<uint16_t>()), sc_core::SC_NS));
                continue;
            }
            const Window& w = g_windows[input.take<uint8_t>() % g_windows.size()];
            const uint64_t offset = input.take<uint16_t>() % w.size;
            uint64_t value = input.take<uint32_t>();
            tlm::tlm_generic_payload t;
            sc_time delay = sc_core::SC_ZERO_TIME;
            const unsigned length = kLengths[(kind >> 2) & 7];
            t.set_command((kind & 3) ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
            t.set_address(w.base + offset);
            t.set_data_ptr(reinterpret_cast<unsigned char*>(&value));
            t.set_data_length(length);
            t.set_streaming_width(length);
            socket->b_transport(t, delay);
            wait(delay);
        }
        finished = true;
    }
};

stereovp::PlatformOptions quiet_uart() {
    stereovp::PlatformOptions o;
    o.uart_out = "/dev/null";
    return o;
}

// Violations are collected, not reported to GoogleTest: there is no test here.
constexpr stereovp::test::TlmProtocolChecker::Options kCollect{false, false};

struct Soc {
    stereovp::test::TlmProtocolChecker checker{"checker", kCollect};
    Driver driver;
    stereovp::Platform platform;
    explicit Soc(stereovp::fuzz::FuzzInput in)
        : driver("driver", in),
          platform(g_config, stereovp::ModelRegistry::global(), quiet_uart(), checker.initiator_socket) {
        driver.socket.bind(checker.target_socket);
    }
};

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    g_config = stereovp::load_config(STEREOVP_FUZZ_CONFIG, {});
    for (const auto& c : g_config.at("components"))
        for (const auto& r : c.at("regions"))
            if (r.at("registers").get<bool>()) g_windows.push_back({r.at("base"), r.at("size")});
    sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    // Longer sequences find nothing shorter ones would not, at a higher cost per input.
    size = std::min<std::size_t>(size, 1024);
    // SystemC elaborates once per context: each input builds and runs in a new one.
    sc_core::sc_simcontext* original = sc_core::sc_get_curr_simcontext();
    sc_core::sc_curr_simcontext = new sc_core::sc_simcontext;
    sc_core::sc_default_global_context = sc_core::sc_curr_simcontext;
    {
        auto soc = std::make_unique<Soc>(stereovp::fuzz::FuzzInput(data, size));
        // An operation takes at least 3 bytes and at most 65 us; what they started gets 1 ms more.
        const double ops = double(size) / 3 + 1;
        sc_core::sc_start(sc_time(ops * 65.536 + 1000, sc_core::SC_US));
        if (!soc->driver.finished) std::abort();  // a bus access that never returned
        for (const auto& v : soc->checker.violations()) std::fprintf(stderr, "TLM protocol violation: %s\n", v.c_str());
        if (!soc->checker.violations().empty()) std::abort();
    }
    delete sc_core::sc_curr_simcontext;
    sc_core::sc_curr_simcontext = original;
    sc_core::sc_default_global_context = original;
    return 0;
}
