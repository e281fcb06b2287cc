#include "models/kernels/simd.h"

#include <stdexcept>
#include <string>

namespace stereovp::kernels {

KernelIsa resolve_kernel_isa(const char* kernel, KernelIsa isa, std::initializer_list<KernelIsa> candidates) {
  if (isa != KernelIsa::Auto) {
    if (!kernel_isa_supported(isa)) throw std::invalid_argument(std::string(kernel) + ": ISA not supported by this CPU");
    return isa;
  }
  for (KernelIsa c : candidates) {
    if (kernel_isa_supported(c)) return c;
  }
  return KernelIsa::Generic;
}

}  // namespace stereovp::kernels
