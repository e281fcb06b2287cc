#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "stereovp/regs/index.h"

namespace stereovp {

/// @brief The register windows of a configured SoC, with the catalog's
/// register names: which register an address is, for traces and the debugger.
class RegisterMap {
public:
    struct Window {
        std::string label;  ///< "uart0", or "gic.distributor" for a block with several windows
        uint64_t base;
        uint64_t size;
        const regs::WindowRegisters* registers;  ///< nullptr when the catalog has no table for it
    };

    /// From the resolved config (its components' `regions` with `registers: true`).
    explicit RegisterMap(const nlohmann::json& config);

    const std::vector<Window>& windows() const { return windows_; }
    const Window* window_at(uint64_t address) const;
    /// Windows whose label is `name` or starts with `name.` (a component's windows).
    std::vector<const Window*> windows_of(const std::string& name) const;
    /// "uart0.FIFO", "gic.distributor.ISENABLER[1]", "uart0+0x0f0" for a hole,
    /// "" outside every register window.
    std::string name(uint64_t address) const;

private:
    std::vector<Window> windows_;
};

}  // namespace stereovp
