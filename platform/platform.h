#pragma once
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/bus/router.h"
#include "models/common/console.h"
#include "models/cpu/arm_cpu.h"
#include "platform/component.h"
#include "platform/model_registry.h"

namespace stereovp {

/// @brief Options of one run that are not part of the SoC config.
struct PlatformOptions {
    std::string uart_out;  ///< file for UART output; empty = stdout
};

/// @brief The elaborated SoC: every component the config names, the
/// interconnect that decodes the config's address map, and the host CPU.
class Platform {
public:
    Platform(const nlohmann::json& config, const ModelRegistry& registry, ElfImage firmware,
             const PlatformOptions& options);
    ~Platform();

    ArmCpu& cpu() { return *cpu_; }
    const nlohmann::json& config() const { return config_; }
    /// Per-component statistics, keyed by instance name.
    nlohmann::json component_reports() const;

private:
    void build_components(const ModelRegistry& registry);
    std::vector<AddressWindow> address_map() const;

    nlohmann::json config_;
    std::unique_ptr<Console> console_;
    std::unique_ptr<Router> router_;
    std::unique_ptr<BuildContext> context_;
    std::vector<std::pair<std::string, std::unique_ptr<Component>>> components_;
    std::unique_ptr<ArmCpu> cpu_;
};

}  // namespace stereovp
