// The core's view of memory from outside the instruction stream: virtual
// addresses through the current EL's stage 1 tables, then physical RAM. Used
// for semihosting buffers, the faulting instruction and abort syndromes.
#include <unicorn/unicorn.h>

#include <algorithm>

#include "models/cpu/arm_cpu.h"
#include "models/cpu/unicorn_util.h"

namespace stereovp {

using namespace aarch64;

TranslationRegime ArmCpu::regime(unsigned el) const {
    TranslationRegime r;
    r.el = el == 0 ? 1 : el;
    r.sctlr = read_sysreg(uc_, kSctlr[r.el]);
    r.tcr = read_sysreg(uc_, kTcr[r.el]);
    r.ttbr0 = read_sysreg(uc_, kTtbr0[r.el]);
    if (r.el == 1) r.ttbr1 = read_sysreg(uc_, TTBR1_EL1);
    return r;
}

MmuResult ArmCpu::translate(uint64_t va, MmuAccess access) const {
    const unsigned el = current_el();
    return translate_stage1(regime(el), va, access, el == 0, [this](uint64_t pa, uint64_t& value) {
        return read_physical(pa, &value, sizeof value);
    });
}

// Only RAM: a table walk or a semihosting buffer must not have device side effects.
bool ArmCpu::read_physical(uint64_t pa, void* data, uint64_t n) const {
    for (const auto& w : ram_windows_)
        if (pa >= w.base && pa - w.base <= w.size && n <= w.size - (pa - w.base))
            return uc_mem_read(uc_, pa, data, n) == UC_ERR_OK;
    return false;
}

bool ArmCpu::write_physical(uint64_t pa, const void* data, uint64_t n) {
    for (const auto& w : ram_windows_)
        if (pa >= w.base && pa - w.base <= w.size && n <= w.size - (pa - w.base))
            return uc_mem_write(uc_, pa, data, n) == UC_ERR_OK;
    return false;
}

// Page by page, since consecutive virtual pages need not be consecutive in RAM.
bool ArmCpu::for_each_page(uint64_t va, uint64_t n, MmuAccess access, const PageVisitor& visit) {
    constexpr uint64_t page = 4096;
    for (uint64_t done = 0; done < n;) {
        const uint64_t chunk = std::min(n - done, page - (va + done) % page);
        const MmuResult r = translate(va + done, access);
        if (r.fault != MmuResult::Fault::none || !visit(r.physical, done, chunk)) return false;
        done += chunk;
    }
    return true;
}

bool ArmCpu::read_virtual(uint64_t va, void* data, uint64_t n, MmuAccess access) {
    auto* out = static_cast<uint8_t*>(data);
    return for_each_page(va, n, access,
                         [&](uint64_t pa, uint64_t at, uint64_t chunk) { return read_physical(pa, out + at, chunk); });
}

bool ArmCpu::write_virtual(uint64_t va, const void* data, uint64_t n) {
    const auto* in = static_cast<const uint8_t*>(data);
    return for_each_page(va, n, MmuAccess::write,
                         [&](uint64_t pa, uint64_t at, uint64_t chunk) { return write_physical(pa, in + at, chunk); });
}

uint64_t ArmCpu::general_register(unsigned n) const {
    if (n < 29) return read_reg(uc_, UC_ARM64_REG_X0 + static_cast<int>(n));
    if (n == 29) return read_reg(uc_, UC_ARM64_REG_X29);
    if (n == 30) return read_reg(uc_, UC_ARM64_REG_X30);
    return read_reg(uc_, UC_ARM64_REG_SP);
}

}  // namespace stereovp
