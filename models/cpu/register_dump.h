#pragma once
#include <string>

#include <unicorn/unicorn.h>

namespace stereovp {

/// The core's registers as a firmware developer reads them after a fault:
/// x0..x30, sp, pc, cpsr with its mode, and the EL1 exception registers.
/// Several lines, each indented and ending in a newline.
std::string dump_registers(uc_engine* uc);

}  // namespace stereovp
