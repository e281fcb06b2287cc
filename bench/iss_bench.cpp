// ISS throughput: the compute_loop firmware on the full VP (stereovp run, as a
// subprocess because SystemC elaborates once per process) beside the same ELF
// on bare Unicorn with no SystemC, in one run. Both figures use the VP's
// instruction count, so they measure the same work.
#include <benchmark/benchmark.h>
#include <unicorn/unicorn.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "models/cpu/elf_image.h"
#include "models/cpu/semihosting.h"

namespace {

std::string g_stereovp, g_elf, g_config;
double g_instructions = 0;
double g_vp_mips = 0, g_bare_mips = 0;

// The VP's own measurement (simulation wall time, no start-up) from its report.
double run_vp_once() {
    const std::string report = "/tmp/stereovp_iss_bench.json";
    const std::string cmd = g_stereovp + " run " + g_config + " --firmware " + g_elf + " --report " + report +
                            " > /dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("stereovp run failed: " + cmd);
    std::ifstream in(report);
    const auto j = nlohmann::json::parse(in);
    g_instructions = j["cpu"]["instructions"].get<double>();
    return j["wall_time"]["simulation_s"].get<double>();
}

void BM_Stereovp(benchmark::State& state) {
    double total = 0;
    for (auto _ : state) {
        const double wall = run_vp_once();
        state.SetIterationTime(wall);
        total += wall;
    }
    g_vp_mips = g_instructions * state.iterations() / total / 1e6;
    state.counters["MIPS"] = g_vp_mips;
}

// Bare Unicorn: DDR as plain RAM, the UART as a stub that is always ready, and
// the VP's own semihosting (the BSP asks for its command line, then exits). No
// time, no bus, no SystemC.
uint64_t uart_read(uc_engine*, uint64_t offset, unsigned, void*) { return offset == 0x2C ? 0x0A : 0; }
void uart_write(uc_engine*, uint64_t, unsigned, uint64_t, void*) {}

class BareHost : public stereovp::Semihosting::Host {
public:
    explicit BareHost(uc_engine* uc) : uc_(uc) {}
    bool read_memory(uint64_t a, void* d, uint64_t n) override { return uc_mem_read(uc_, a, d, n) == UC_ERR_OK; }
    bool write_memory(uint64_t a, const void* d, uint64_t n) override { return uc_mem_write(uc_, a, d, n) == UC_ERR_OK; }
    uint64_t now_ps() override { return 0; }
    void output(int, std::string_view) override {}

private:
    uc_engine* uc_;
};

struct Bare {
    stereovp::Semihosting semihosting;
    BareHost host;
};

void on_hlt(uc_engine* uc, uint64_t address, uint32_t, void* user) {
    auto* bare = static_cast<Bare*>(user);
    uint64_t op = 0, param = 0;
    uc_reg_read(uc, UC_ARM64_REG_X0, &op);
    uc_reg_read(uc, UC_ARM64_REG_X1, &param);
    const auto r = bare->semihosting.call(static_cast<uint32_t>(op), param, bare->host);
    if (r.exit || r.bad_pointer) {
        uc_emu_stop(uc);
        return;
    }
    const uint64_t next = address + 4;
    uc_reg_write(uc, UC_ARM64_REG_X0, &r.x0);
    uc_reg_write(uc, UC_ARM64_REG_PC, &next);
}

double run_bare_once(const stereovp::ElfImage& img) {
    uc_engine* uc;
    uc_open(UC_ARCH_ARM64, UC_MODE_ARM, &uc);
    uc_ctl_set_cpu_model(uc, UC_CPU_ARM64_A53);
    uc_mem_map(uc, 0, 0x80000000ull, UC_PROT_ALL);
    uc_mmio_map(uc, 0xFF000000, 0x1000, uart_read, nullptr, uart_write, nullptr);
    Bare bare{{}, BareHost(uc)};
    bare.semihosting.set_command_line({g_elf});
    uc_hook h;
    for (const auto& s : img.segments) {
        uc_mem_write(uc, s.address, s.bytes.data(), s.bytes.size());
        for (uint64_t off = 0; s.executable && off + 4 <= s.bytes.size(); off += 4) {
            uint32_t insn;
            std::memcpy(&insn, s.bytes.data() + off, 4);
            if (insn == stereovp::Semihosting::kHltEncoding)
                uc_hook_add(uc, &h, UC_HOOK_CODE, reinterpret_cast<void*>(&on_hlt), &bare, s.address + off,
                            s.address + off);
        }
    }
    const auto t0 = std::chrono::steady_clock::now();
    uc_emu_start(uc, img.entry, ~uint64_t{0}, 0, 0);
    const auto t1 = std::chrono::steady_clock::now();
    uc_close(uc);
    return std::chrono::duration<double>(t1 - t0).count();
}

void BM_BareUnicorn(benchmark::State& state) {
    const auto img = stereovp::ElfImage::load(g_elf);
    double total = 0;
    for (auto _ : state) {
        const double wall = run_bare_once(img);
        state.SetIterationTime(wall);
        total += wall;
    }
    g_bare_mips = g_instructions * state.iterations() / total / 1e6;
    state.counters["MIPS"] = g_bare_mips;
}

}  // namespace

BENCHMARK(BM_Stereovp)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_BareUnicorn)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);

int main(int argc, char** argv) {
    g_stereovp = STEREOVP_BIN;
    g_elf = STEREOVP_FIRMWARE "/compute_loop.elf";
    g_config = STEREOVP_SOURCE_DIR "/configs/zu9eg.yaml";
    benchmark::Initialize(&argc, argv);
    run_vp_once();  // instruction count for both figures
    benchmark::RunSpecifiedBenchmarks();
    std::printf("\nISS: stereovp %.0f MIPS, bare Unicorn %.0f MIPS, ratio %.2f (%.0f instructions)\n", g_vp_mips,
                g_bare_mips, g_bare_mips > 0 ? g_vp_mips / g_bare_mips : 0.0, g_instructions);
    return 0;
}
