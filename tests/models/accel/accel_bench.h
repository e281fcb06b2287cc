// Shared rig of the HLS block benches: blocks built from config entries by
// type, one register initiator per block through the TLM protocol checker,
// images fed and collected through AXI-Stream channels, and a run that fails
// when the bench body never finished (tests/support/sc_bench.h).
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <tlm_utils/simple_initiator_socket.h>

#include "models/accel/hls_block_registry.h"
#include "models/kernels/image.h"
#include "models/stream/axi_stream.h"
#include "stereovp/regs/hls_control.h"
#include "tests/support/register_io.h"
#include "tests/support/sc_bench.h"
#include "tests/support/tlm_protocol_checker.h"

namespace stereovp::test {

// Bench streams run as fast as the fastest block here (300 MHz), so the block's own
// II and clock set the pace, as in a design whose streams share the block's clock.
constexpr uint64_t kStreamClock = 300000000;

/// A config entry of `type` with narrow line buffers; `extra` overrides keys.
inline nlohmann::json block_config(const std::string& name, const std::string& type, nlohmann::json extra = {}) {
    nlohmann::json c = {{"name", name}, {"type", type}, {"clock", 100000000}, {"ii", 1},
                        {"max_width", 64}, {"max_height", 32}};
    if (!extra.is_null()) c.update(extra);
    return c;
}

inline kernels::Image8 texture(int w, int h, unsigned seed) {
    std::mt19937 rng(seed);
    kernels::Image8 img(w, h);
    for (auto& p : img.pixels) p = static_cast<uint8_t>(rng());
    return img;
}

/// @brief Drives blocks' registers from one initiator socket per block, each
/// through a TLM protocol checker; the body runs in a thread and must run to
/// its end (checked by run()).
struct Bench : sc_core::sc_module {
    SC_HAS_PROCESS(Bench);
    std::vector<std::unique_ptr<tlm_utils::simple_initiator_socket<Bench>>> sockets;
    std::vector<std::unique_ptr<TlmProtocolChecker>> checkers;
    std::function<void(Bench&)> body;
    BenchBody completion{"accel bench body"};
    // Sockets exist only if made in the constructor (SystemC's rule for ports).
    Bench(sc_core::sc_module_name n, const std::vector<StreamBlock*>& blocks) : sc_module(n) {
        for (StreamBlock* b : blocks) {
            const std::string index = std::to_string(sockets.size());
            sockets.push_back(std::make_unique<tlm_utils::simple_initiator_socket<Bench>>(("socket_" + index).c_str()));
            checkers.push_back(std::make_unique<TlmProtocolChecker>(("checker_" + index).c_str()));
            sockets.back()->bind(checkers.back()->target_socket);
            checkers.back()->initiator_socket.bind(b->target_socket);
        }
        SC_THREAD(thread);
    }
    uint32_t rd(unsigned block, uint32_t offset) {
        uint32_t v = 0;
        EXPECT_EQ(register_access(*sockets.at(block), false, offset, v), tlm::TLM_OK_RESPONSE) << "read " << offset;
        return v;
    }
    void wr(unsigned block, uint32_t offset, uint32_t v) {
        EXPECT_EQ(register_access(*sockets.at(block), true, offset, v), tlm::TLM_OK_RESPONSE) << "write " << offset;
    }
    void start(unsigned block, int w, int h) {
        namespace hc = regs::hls_control;
        wr(block, hc::WIDTH::offset, uint32_t(w));
        wr(block, hc::HEIGHT::offset, uint32_t(h));
        wr(block, hc::CTRL::offset, hc::CTRL::AP_START::mask);
    }
    /// Simulates until nothing is left to do; fails the test if the body is
    /// still waiting then (a deadlock: its checks would never have run).
    void run() { run_bench(); }

private:
    void thread() {
        completion.run([this] { body(*this); });
    }
};

/// Writes an image in packets of `chunk` bytes (not line-aligned), TLAST on the last.
template <typename T>
void feed(AxiStreamChannel& ch, const kernels::Image<T>& img, std::size_t chunk) {
    const auto* bytes = reinterpret_cast<const uint8_t*>(img.pixels.data());
    const std::size_t size = img.pixels.size() * sizeof(T);
    for (std::size_t at = 0; at < size; at += chunk) {
        StreamPacket p;
        p.data.assign(bytes + at, bytes + std::min(size, at + chunk));
        p.last = at + chunk >= size;
        ch.write(std::move(p));
    }
}

/// Reads h lines of w pixels of T; framing_ok: one line per packet, TUSER first, TLAST last.
template <typename T>
kernels::Image<T> collect_as(AxiStreamChannel& ch, int w, int h, bool* framing_ok = nullptr) {
    kernels::Image<T> out(w, h);
    bool ok = true;
    for (int y = 0; y < h; ++y) {
        StreamPacket p;
        ch.read(p);
        const bool whole = p.data.size() == std::size_t(w) * sizeof(T);
        ok = ok && whole && p.user == (y == 0) && p.last == (y == h - 1);
        std::memcpy(out.row(y), p.data.data(), std::min(p.data.size(), std::size_t(w) * sizeof(T)));
    }
    if (framing_ok) *framing_ok = ok;
    return out;
}

inline kernels::Image8 collect(AxiStreamChannel& ch, int w, int h, bool* framing_ok = nullptr) {
    return collect_as<uint8_t>(ch, w, h, framing_ok);
}

}  // namespace stereovp::test
