// dvs_stereo as a config component: its register window, its two streams, and
// its recording, generated (or read) once at elaboration.
#include "models/bus/interconnect.h"
#include "models/common/model_registry.h"
#include "models/periph/dvs_stereo.h"

namespace stereovp {

namespace {

class DvsStereoComponent : public Component {
public:
    DvsStereoComponent(const nlohmann::json& cfg, BuildContext& ctx)
        : DvsStereoComponent(cfg.at("name").get<std::string>(), model::dvs_stereo::from_config(cfg), ctx) {}
    tlm::tlm_target_socket<32>* target(const std::string&) override { return &dvs_.target_socket; }
    void report(nlohmann::json& out) const override { out = dvs_.report(); }
    std::vector<std::string> activity() const override { return dvs_.activity(); }

private:
    DvsStereoComponent(const std::string& name, const model::dvs_stereo::Params& p, BuildContext& ctx)
        : dvs_(name.c_str(), p, dvs_recording(p, ctx.decode_image)) {
        dvs_.connect(ctx.stream(name + ".m_axis_left"), ctx.stream(name + ".m_axis_right"));
        dvs_.set_trace(ctx.interconnect->trace());
    }
    DvsStereo dvs_;
};

}  // namespace

STEREOVP_REGISTER_MODEL(dvs_stereo, DvsStereoComponent);

}  // namespace stereovp
