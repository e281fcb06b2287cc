// Which instruction set a kernel's hot loops run on. Every kernel keeps one
// loop body (an always_inline template) compiled once per target and picks a
// variant at run time; the loops are integer arithmetic, so every variant
// gives the same bits (the tests force each one).
#pragma once

#include <initializer_list>

namespace stereovp::kernels {

enum class KernelIsa { Auto, Generic, Avx2, Avx512Popcnt };

#if defined(__x86_64__) && defined(__GNUC__)
#define STEREOVP_X86_CLONES 1
#endif

/// Whether this CPU runs `isa` (Auto and Generic always).
inline bool kernel_isa_supported(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::Auto:
    case KernelIsa::Generic:
      return true;
#ifdef STEREOVP_X86_CLONES
    case KernelIsa::Avx2:
      return __builtin_cpu_supports("avx2");
    case KernelIsa::Avx512Popcnt:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
             __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512vpopcntdq");
#endif
    default:
      return false;
  }
}

/// `isa` itself when supported (throws std::invalid_argument naming `kernel`
/// otherwise); for Auto the best of `candidates` the CPU has, else Generic.
KernelIsa resolve_kernel_isa(const char* kernel, KernelIsa isa,
                             std::initializer_list<KernelIsa> candidates);

}  // namespace stereovp::kernels
