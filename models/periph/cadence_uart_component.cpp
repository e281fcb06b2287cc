// cadence_uart as a config component: console output, interrupt to the GIC.
#include "models/common/model_registry.h"
#include "models/periph/cadence_uart.h"
#include "stereovp/model/cadence_uart.h"

namespace stereovp {

namespace {

class UartComponent : public Component {
public:
    UartComponent(const nlohmann::json& cfg, BuildContext& ctx)
        : uart_(cfg.at("name").get<std::string>().c_str(), ctx.uart_console) {
        const auto p = model::cadence_uart::from_config(cfg);
        InterruptLine& line = ctx.interrupt(p.irq);
        uart_.irq.connect([&line](bool level) { line.set(level); });
    }
    tlm::tlm_target_socket<32>* target(const std::string&) override { return &uart_.target_socket; }
    void report(nlohmann::json& out) const override { out["tx_bytes"] = uart_.bytes_transmitted(); }

private:
    CadenceUart uart_;
};

}  // namespace

STEREOVP_REGISTER_MODEL(cadence_uart, UartComponent);

}  // namespace stereovp
