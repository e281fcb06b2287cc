// The Verilated models this binary carries: one per instance of the configs it
// was built for (CMake STEREOVP_RTL_CONFIGS), each registered by its adapter.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "models/rtl/verilated_block.h"

namespace stereovp {

/// @brief One built Verilated model: the catalog type, the instance it was
/// generated for and its Verilog parameters (compile-time in Verilator).
struct RtlModelInfo {
    std::string type, config, instance;
    std::map<std::string, long long> params;
    std::function<std::unique_ptr<VerilatedBlock>()> make;
};

/// Every model registered, in registration order.
const std::vector<RtlModelInfo>& rtl_models();
/// The model of `type` built with exactly `params`; null if there is none.
const RtlModelInfo* find_rtl_model(const std::string& type, const std::map<std::string, long long>& params);

/// @brief Registers a model from a static initialiser (the generated adapters).
struct RtlModelRegistration {
    explicit RtlModelRegistration(RtlModelInfo info);
};

}  // namespace stereovp
