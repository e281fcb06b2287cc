// `implementation: rtl` entries: the Verilated model built for the entry's type
// and parameters, as a config component like HlsComponent.
#include <map>
#include <memory>
#include <string>

#include "models/accel/hls_block_registry.h"
#include "models/common/model_registry.h"
#include "models/rtl/rtl_block.h"
#include "models/rtl/rtl_model_registry.h"

namespace stereovp {

namespace {

std::string param_list(const std::map<std::string, long long>& params) {
    std::string s;
    for (const auto& [name, value] : params) s += (s.empty() ? "" : " ") + name + "=" + std::to_string(value);
    return s;
}

std::string missing_model(const std::string& type, const std::map<std::string, long long>& params) {
    std::string built;
    for (const RtlModelInfo& m : rtl_models())
        if (m.type == type) built += "\n  " + m.config + "." + m.instance + ": " + param_list(m.params);
    return "rtl: this build has no Verilated " + type + " with " + param_list(params) +
           " (Verilator parameters are fixed when a model is built). " +
           (built.empty() ? "It has no " + type + " model at all." : "Its " + type + " models:" + built) +
           "\n  To build one, put the config in configs/<name>.yaml and reconfigure with "
           "-DSTEREOVP_RTL_CONFIGS=\"census_640x480;<name>\", then rebuild";
}

// The other end of a port's stream is cycle-driven too: it takes a beat per packet.
bool peer_is_rtl(const nlohmann::json& config, const std::string& endpoint) {
    for (const auto& s : config.at("streams")) {
        const bool from = s.at("from") == endpoint, to = s.at("to") == endpoint;
        if (!from && !to) continue;
        const std::string peer = s.at(from ? "to_instance" : "from_instance");
        for (const auto& c : config.at("components"))
            if (c.at("name") == peer) return c.value("implementation", std::string()) == "rtl";
    }
    return false;
}

class RtlComponent : public Component {
public:
    RtlComponent(const nlohmann::json& cfg, BuildContext& ctx) {
        const std::string name = cfg.at("name"), type = cfg.at("type");
        const auto params = cfg.at("rtl_params").get<std::map<std::string, long long>>();
        const RtlModelInfo* model = find_rtl_model(type, params);
        if (!model) throw ConfigEntryError("implementation", missing_model(type, params));
        block_ = std::make_unique<RtlBlock>(name.c_str(), model->make(), hls_block_spec_of(cfg));
        for (const std::string& port : block_->port_names()) {
            const std::string endpoint = name + "." + port;
            block_->connect(port, ctx.stream(endpoint), peer_is_rtl(ctx.config, endpoint));
        }
        connect_block_irq(block_->irq, cfg, ctx);
    }
    tlm::tlm_target_socket<32>* target(const std::string&) override { return &block_->target_socket; }
    void report(nlohmann::json& out) const override { out = block_->report(); }
    std::vector<std::string> activity() const override { return block_->activity(); }

private:
    std::unique_ptr<RtlBlock> block_;
};

const ModelRegistration registration(kRtlModelType, component_factory<RtlComponent>());

}  // namespace

}  // namespace stereovp
