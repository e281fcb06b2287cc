// zynqmp_apu as a config component: a register window, no wires.
#include "models/common/model_registry.h"
#include "models/periph/zynqmp_apu.h"

namespace stereovp {

namespace {

class ApuComponent : public Component {
public:
    ApuComponent(const nlohmann::json& cfg, BuildContext&) : apu_(cfg.at("name").get<std::string>().c_str()) {}
    tlm::tlm_target_socket<32>* target(const std::string&) override { return &apu_.target_socket; }

private:
    ZynqmpApu apu_;
};

}  // namespace

STEREOVP_REGISTER_MODEL(zynqmp_apu, ApuComponent);

}  // namespace stereovp
