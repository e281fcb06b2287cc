// Cycle-level driver of a Verilated HLS block (the generated RTL of one
// catalog type, prefix Vblk): AXI4-Lite register access, AXI4-Stream inputs
// with random valid gaps and outputs with random back-pressure (both kept to
// the AXI rules: VALID stays up until the handshake), framing checks, and the
// instance's parameters from the generator's per-instance file rtl/params/<inst>.vc.
#pragma once

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rtl_model.h"  // the instance's Verilated class as Vblk
#include "verilated.h"

namespace stereovp::rtl_test {

/// The -GNAME=value lines of a generated rtl/params/<instance>.vc file.
inline std::map<std::string, long> read_params(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::map<std::string, long> params;
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("-G", 0) != 0) continue;
        const auto eq = line.find('=');
        params[line.substr(2, eq - 2)] = std::stol(line.substr(eq + 1));
    }
    return params;
}

/// One AXI4-Stream slave port of the block, driven from a list of beats.
struct InPort {
    void* tdata;
    unsigned bytes;
    CData* tvalid;
    CData* tready;
    std::vector<uint64_t> beats;
    std::size_t next = 0;
};

/// One AXI4-Stream master port, collecting beats with their TLAST/TUSER.
struct OutPort {
    const void* tdata;
    unsigned bytes;
    CData* tvalid;
    CData* tready;
    CData* tlast;
    CData* tuser;
    std::vector<uint64_t> beats;
    std::vector<bool> last, user;
};

/// @brief Runs one Vblk model: registers, streams, clock.
class BlockDriver {
public:
    explicit BlockDriver(unsigned seed) : rng_(seed) {
        m_.ap_rst_n = 0;
        for (int i = 0; i < 4; ++i) tick();
        m_.ap_rst_n = 1;
        tick();
    }

    Vblk& model() { return m_; }
    uint64_t cycle() const { return cycle_; }
    /// Probability (percent) that an idle input offers its next beat / an output takes one.
    void set_traffic(int valid_percent, int ready_percent) {
        valid_percent_ = valid_percent;
        ready_percent_ = ready_percent;
    }
    void add_input(InPort p) { in_.push_back(std::move(p)); }
    void add_output(OutPort p) { out_.push_back(std::move(p)); }
    std::vector<InPort>& inputs() { return in_; }
    std::vector<OutPort>& outputs() { return out_; }

    void write(uint32_t addr, uint32_t data) {
        m_.s_axi_control_awaddr = addr;
        m_.s_axi_control_awvalid = 1;
        m_.s_axi_control_wdata = data;
        m_.s_axi_control_wstrb = 0xF;
        m_.s_axi_control_wvalid = 1;
        bool aw = false, w = false;
        for (int t = 0; !(aw && w); ++t) {
            settle();
            const bool aw_now = m_.s_axi_control_awvalid && m_.s_axi_control_awready;
            const bool w_now = m_.s_axi_control_wvalid && m_.s_axi_control_wready;
            tick();
            if (aw_now) aw = true, m_.s_axi_control_awvalid = 0;
            if (w_now) w = true, m_.s_axi_control_wvalid = 0;
            if (t > 1000) throw std::runtime_error("AXI4-Lite write not accepted");
        }
        m_.s_axi_control_bready = 1;
        for (int t = 0;; ++t) {
            settle();
            const bool b = m_.s_axi_control_bvalid;
            if (b && m_.s_axi_control_bresp != 0) throw std::runtime_error("write error response");
            tick();
            if (b) break;
            if (t > 1000) throw std::runtime_error("no write response");
        }
        m_.s_axi_control_bready = 0;
    }

    uint32_t read(uint32_t addr) {
        m_.s_axi_control_araddr = addr;
        m_.s_axi_control_arvalid = 1;
        for (int t = 0;; ++t) {
            settle();
            const bool ar = m_.s_axi_control_arready;
            tick();
            if (ar) break;
            if (t > 1000) throw std::runtime_error("AXI4-Lite read not accepted");
        }
        m_.s_axi_control_arvalid = 0;
        m_.s_axi_control_rready = 1;
        for (int t = 0;; ++t) {
            settle();
            const bool r = m_.s_axi_control_rvalid;
            const uint32_t data = m_.s_axi_control_rdata;
            tick();
            if (r) {
                m_.s_axi_control_rready = 0;
                return data;
            }
            if (t > 1000) throw std::runtime_error("no read data");
        }
    }

    /// Streams until every output holds `beats` beats; false on timeout.
    bool run_streams(std::size_t beats, uint64_t max_cycles) {
        for (uint64_t t = 0; t < max_cycles; ++t) {
            bool all = true;
            for (const OutPort& o : out_) all = all && o.beats.size() >= beats;
            if (all) return true;
            stream_cycle();
        }
        return false;
    }

    /// Cycles from the first accepted input beat to the first output beat.
    int64_t first_latency() const { return first_out_ - first_in_; }

private:
    bool chance(int percent) { return int(rng_() % 100) < percent; }

    void settle() {
        m_.ap_clk = 0;
        m_.eval();
    }
    void tick() {
        m_.ap_clk = 0;
        m_.eval();
        m_.ap_clk = 1;
        m_.eval();
        ++cycle_;
    }

    void stream_cycle() {
        for (InPort& p : in_) {
            if (!*p.tvalid && p.next < p.beats.size() && chance(valid_percent_)) {
                std::memcpy(p.tdata, &p.beats[p.next], p.bytes);
                *p.tvalid = 1;
            }
        }
        for (OutPort& o : out_) *o.tready = chance(ready_percent_);
        settle();
        std::vector<bool> took(in_.size());
        for (std::size_t i = 0; i < in_.size(); ++i) took[i] = *in_[i].tvalid && *in_[i].tready;
        for (OutPort& o : out_) {
            if (*o.tvalid && *o.tready) {
                uint64_t v = 0;
                std::memcpy(&v, o.tdata, o.bytes);
                o.beats.push_back(v);
                o.last.push_back(*o.tlast);
                o.user.push_back(*o.tuser);
                if (first_out_ < 0) first_out_ = int64_t(cycle_);
            }
        }
        if (!took.empty() && took[0] && first_in_ < 0) first_in_ = int64_t(cycle_);
        tick();
        for (std::size_t i = 0; i < in_.size(); ++i) {
            if (!took[i]) continue;
            ++in_[i].next;
            *in_[i].tvalid = 0;
        }
    }

    Vblk m_;
    std::mt19937 rng_;
    uint64_t cycle_ = 0;
    int valid_percent_ = 100, ready_percent_ = 100;
    int64_t first_in_ = -1, first_out_ = -1;
    std::vector<InPort> in_;
    std::vector<OutPort> out_;
};

/// Register offsets of the ap_ctrl_hs block every hls type shares.
namespace reg {
inline constexpr uint32_t CTRL = 0x00, GIE = 0x04, IER = 0x08, ISR = 0x0C, WIDTH = 0x10, HEIGHT = 0x18;
inline constexpr uint32_t param(int i) { return 0x20 + 8 * uint32_t(i); }
}  // namespace reg

/// TLAST at the end of every row and TUSER on the first beat of the frame, on every output.
inline void expect_framing(const OutPort& o, int width, int height) {
    ASSERT_EQ(o.beats.size(), std::size_t(width) * height);
    for (std::size_t i = 0; i < o.beats.size(); ++i) {
        ASSERT_EQ(o.last[i], (i % width) == std::size_t(width - 1)) << "TLAST at beat " << i;
        ASSERT_EQ(o.user[i], i == 0) << "TUSER at beat " << i;
    }
}

/// @brief One frame through the block: WIDTH/HEIGHT and `regs` written, the
/// inputs' beats streamed (one list per input port, catalog order), ap_start;
/// returns when every output has its W x H beats and AP_DONE reads set.
inline void run_frame(BlockDriver& drv, int width, int height,
                      const std::vector<std::vector<uint64_t>>& inputs,
                      const std::vector<std::pair<uint32_t, uint32_t>>& regs = {}) {
    ASSERT_EQ(inputs.size(), drv.inputs().size());
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        drv.inputs()[i].beats = inputs[i];
        drv.inputs()[i].next = 0;
    }
    for (OutPort& o : drv.outputs()) o.beats.clear(), o.last.clear(), o.user.clear();
    drv.write(reg::WIDTH, uint32_t(width));
    drv.write(reg::HEIGHT, uint32_t(height));
    for (const auto& [addr, value] : regs) drv.write(addr, value);
    drv.write(reg::CTRL, 1);
    const std::size_t n = std::size_t(width) * height;
    ASSERT_TRUE(drv.run_streams(n, 200 * n + 100000)) << "frame did not complete";
    for (int t = 0; t < 10; ++t) drv.run_streams(n, 1);   // the last beat's done reaches CTRL
    const uint32_t ctrl = drv.read(reg::CTRL);
    EXPECT_EQ(ctrl & 0xE, 0xEu) << "AP_DONE | AP_IDLE | AP_READY after the frame";
    EXPECT_EQ(ctrl & 1, 0u) << "AP_START cleared itself";
    for (const OutPort& o : drv.outputs()) expect_framing(o, width, height);
}

/// The beats of an image, one pixel (of up to 8 bytes) per beat, raster order.
template <typename T>
std::vector<uint64_t> beats_of(const std::vector<T>& pixels) {
    return std::vector<uint64_t>(pixels.begin(), pixels.end());
}

}  // namespace stereovp::rtl_test
