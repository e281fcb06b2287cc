// ISS throughput: firmware on the full VP (stereovp run, as a subprocess
// because SystemC elaborates once per process) beside the same ELF on bare
// Unicorn with no SystemC, in one run, for two workloads: compute_loop
// (register-only integer work) and store_loop (memset + memcpy of 64 MiB).
// Both sides of a workload use the VP's instruction count, so they measure
// the same work, and both divide by process CPU time: the machine is shared
// (2 cores, several builds), and CPU time is what a busy neighbour does not
// inflate.
#include <benchmark/benchmark.h>
#include <unicorn/unicorn.h>

#include <ctime>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/cpu/elf_image.h"
#include "models/cpu/semihosting.h"

namespace {

struct Workload {
    std::string name;
    std::string elf;
    double instructions = 0;
    double vp_mips = 0;
    double bare_mips = 0;
};

std::string g_stereovp, g_config;

// The VP's own measurement (the simulation's CPU time, no start-up) from its report.
double run_vp_once(Workload& w) {
    const std::string report = "/tmp/stereovp_iss_bench_" + w.name + ".json";
    const std::string cmd =
        g_stereovp + " run " + g_config + " --firmware " + w.elf + " --report " + report + " > /dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("stereovp run failed: " + cmd);
    std::ifstream in(report);
    const auto j = nlohmann::json::parse(in);
    w.instructions = j["cpu"]["instructions"].get<double>();
    return j["cpu_time_s"].get<double>();
}

void BM_Stereovp(benchmark::State& state, Workload* w) {
    double total = 0;
    for (auto _ : state) {
        const double wall = run_vp_once(*w);
        state.SetIterationTime(wall);
        total += wall;
    }
    w->vp_mips = w->instructions * state.iterations() / total / 1e6;
    state.counters["MIPS"] = w->vp_mips;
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

double cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

double run_bare_once(const stereovp::ElfImage& img, const std::string& path) {
    uc_engine* uc;
    uc_open(UC_ARCH_ARM64, UC_MODE_ARM, &uc);
    // The ISS as the VP configures it (models/cpu/unicorn_util.cpp): Unicorn's
    // default 1 KiB page would measure Unicorn's default, not the VP's cost.
    uc_ctl_set_page_size(uc, 4096);
    uc_ctl_set_cpu_model(uc, UC_CPU_ARM64_A53);
    uc_mem_map(uc, 0, 0x80000000ull, UC_PROT_ALL);
    uc_mmio_map(uc, 0xFF000000, 0x1000, uart_read, nullptr, uart_write, nullptr);
    Bare bare{{}, BareHost(uc)};
    bare.semihosting.set_command_line({path});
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
    const double t0 = cpu_seconds();
    uc_emu_start(uc, img.entry, ~uint64_t{0}, 0, 0);
    const double t1 = cpu_seconds();
    uc_close(uc);
    return t1 - t0;
}

void BM_BareUnicorn(benchmark::State& state, Workload* w) {
    const auto img = stereovp::ElfImage::load(w->elf);
    double total = 0;
    for (auto _ : state) {
        const double wall = run_bare_once(img, w->elf);
        state.SetIterationTime(wall);
        total += wall;
    }
    w->bare_mips = w->instructions * state.iterations() / total / 1e6;
    state.counters["MIPS"] = w->bare_mips;
}

}  // namespace

int main(int argc, char** argv) {
    g_stereovp = STEREOVP_BIN;
    g_config = STEREOVP_SOURCE_DIR "/configs/zu9eg.yaml";
    std::vector<Workload> workloads = {{"compute_loop", STEREOVP_FIRMWARE "/compute_loop.elf"},
                                       {"store_loop", STEREOVP_FIRMWARE "/store_loop.elf"}};
    benchmark::Initialize(&argc, argv);
    for (auto& w : workloads) {
        run_vp_once(w);  // instruction count for both figures
        benchmark::RegisterBenchmark(("BM_Stereovp/" + w.name).c_str(), BM_Stereovp, &w)
            ->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
        benchmark::RegisterBenchmark(("BM_BareUnicorn/" + w.name).c_str(), BM_BareUnicorn, &w)
            ->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
    }
    benchmark::RunSpecifiedBenchmarks();
    std::printf("\nUnicorn %s\n", STEREOVP_UNICORN_VERSION);
    for (const auto& w : workloads)
        std::printf("ISS %-12s: stereovp %.0f MIPS, bare Unicorn %.0f MIPS, ratio %.2f (%.0f instructions)\n",
                    w.name.c_str(), w.vp_mips, w.bare_mips, w.bare_mips > 0 ? w.vp_mips / w.bare_mips : 0.0,
                    w.instructions);
    return 0;
}
