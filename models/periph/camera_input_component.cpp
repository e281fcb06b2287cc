// camera_input as a config component: its register window, its stream end
// (the cross-clock FIFO), and its frames decoded by the platform.
#include "models/bus/interconnect.h"
#include "models/common/model_registry.h"
#include "models/periph/camera_input.h"

namespace stereovp {

namespace {

// The comma-separated list of the `frames` key, each decoded to width x height grey.
std::vector<std::vector<uint8_t>> load_frames(const model::camera_input::Params& p, BuildContext& ctx) {
    std::vector<std::vector<uint8_t>> frames;
    std::size_t begin = 0;
    for (;;) {
        const std::size_t comma = p.frames.find(',', begin);
        const std::string file = p.frames.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
        if (file.empty()) throw ConfigEntryError("frames", "an empty file name in '" + p.frames + "'");
        if (!ctx.load_frame) throw ConfigEntryError("frames", "this program cannot decode images");
        frames.push_back(ctx.load_frame(file, unsigned(p.width), unsigned(p.height)));
        if (comma == std::string::npos) break;
        begin = comma + 1;
    }
    return frames;
}

// The clock of the component reading `endpoint`'s stream: the FIFO's read side
// (the stream's own clock is the slower end's, which is the camera's here).
uint64_t reader_clock(const nlohmann::json& config, const std::string& endpoint) {
    for (const auto& s : config.at("streams")) {
        if (s.at("from") != endpoint) continue;
        for (const auto& c : config.at("components"))
            if (c.at("name") == s.at("to_instance") && c.contains("clock")) return c.at("clock").get<uint64_t>();
        return s.at("clock").get<uint64_t>();
    }
    return 0;
}

class CameraComponent : public Component {
public:
    CameraComponent(const nlohmann::json& cfg, BuildContext& ctx)
        : CameraComponent(cfg.at("name").get<std::string>(), model::camera_input::from_config(cfg), ctx) {}
    tlm::tlm_target_socket<32>* target(const std::string&) override { return &camera_.target_socket; }
    void report(nlohmann::json& out) const override { out = camera_.report(); }
    std::vector<std::string> activity() const override { return camera_.activity(); }

private:
    CameraComponent(const std::string& name, const model::camera_input::Params& p, BuildContext& ctx)
        : camera_(name.c_str(), p, load_frames(p, ctx)) {
        camera_.connect(ctx.stream(name + ".m_axis"), reader_clock(ctx.config, name + ".m_axis"));
        camera_.set_trace(ctx.interconnect->trace());
    }
    // report() settles the FIFO up to now, which changes what it reports, not what happened.
    mutable CameraInput camera_;
};

}  // namespace

STEREOVP_REGISTER_MODEL(camera_input, CameraComponent);

}  // namespace stereovp
