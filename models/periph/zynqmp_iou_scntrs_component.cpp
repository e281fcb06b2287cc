// zynqmp_iou_scntrs as a config component: its registers are only stored
// (gen/blocks/zynqmp_iou_scntrs.yaml says why); the counter is the generic timer's.
#include "models/common/model_registry.h"
#include "models/periph/plain_registers.h"
#include "stereovp/regs/zynqmp_iou_scntrs.h"

namespace stereovp {

namespace {

namespace scntrs = regs::zynqmp_iou_scntrs;

class ScntrsComponent : public Component {
public:
    ScntrsComponent(const nlohmann::json& cfg, BuildContext&)
        : regs_(cfg.at("name").get<std::string>().c_str(), scntrs::registers, scntrs::reserved) {}
    tlm::tlm_target_socket<32>* target(const std::string&) override { return &regs_.target_socket; }

private:
    PlainRegisters regs_;
};

}  // namespace

STEREOVP_REGISTER_MODEL(zynqmp_iou_scntrs, ScntrsComponent);

}  // namespace stereovp
