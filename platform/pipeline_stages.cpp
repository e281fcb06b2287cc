#include "platform/pipeline_stages.h"

#include <cmath>

namespace stereovp {

namespace {

double ceil_div(double bytes, double per_beat) { return std::ceil(bytes / per_beat); }

const nlohmann::json* component(const nlohmann::json& config, const std::string& name) {
    for (const auto& c : config.at("components"))
        if (c.at("name") == name) return &c;
    return nullptr;
}

void block_stages(const PipelineInputs& in, const std::set<std::string>& blocks, std::vector<PipelineStage>& out) {
    for (const auto& b : blocks) {
        const auto& r = in.components.at(b);
        const double cycles = r.at("width").get<double>() * r.at("height").get<double>() * r.at("ii").get<double>();
        out.push_back({b, "block", cycles / r.at("clock_hz").get<double>()});
    }
}

void stream_stages(const PipelineInputs& in, double frames, std::vector<PipelineStage>& out) {
    for (const auto& [name, s] : in.streams.items()) {
        const double bytes = s.at("bytes").get<double>() / frames;
        if (bytes <= 0) continue;
        const double beats = ceil_div(bytes, s.at("width_bits").get<double>() / 8);
        out.push_back({name, "stream", beats / s.at("clock_hz").get<double>()});
    }
}

void dma_stages(const PipelineInputs& in, double frames, std::vector<PipelineStage>& out) {
    for (const auto& c : in.config.at("components")) {
        if (c.at("type") != "axi_dma" || !in.components.contains(c.at("name"))) continue;
        const std::string name = c.at("name");
        const double per_beat = c.at("data_width").get<double>() / 8, clock = c.at("clock").get<double>();
        for (const char* channel : {"mm2s", "s2mm"}) {
            const double bytes = in.components.at(name).at(channel).at("bytes").get<double>() / frames;
            if (bytes > 0) out.push_back({name + "." + channel, "dma", ceil_div(bytes, per_beat) / clock});
        }
    }
}

// A camera sends a frame per frame period, whatever reads it.
void camera_stages(const PipelineInputs& in, std::vector<PipelineStage>& out) {
    for (const auto& c : in.config.at("components")) {
        if (c.at("type") != "camera_input" || !in.components.contains(c.at("name"))) continue;
        const auto& r = in.components.at(c.at("name"));
        out.push_back({c.at("name"), "camera", r.at("frame_period_ps").get<double>() * 1e-12});
    }
}

void port_stages(const PipelineInputs& in, double frames, std::vector<PipelineStage>& out) {
    if (!in.bus.contains("links")) return;
    const auto& ports = in.config.at("interconnect").at("ports");
    for (const auto& [name, link] : in.bus.at("links").items()) {
        if (!link.is_object()) continue;
        const std::string port = name.substr(0, name.find('.'));
        if (!ports.contains(port)) continue;
        const auto& p = ports.at(port);
        const double bytes = (link.value("bytes_read", 0.0) + link.value("bytes_written", 0.0)) / frames;
        if (bytes <= 0) continue;
        const double bursts = link.value("transactions", 0.0) / frames;
        const double cycles = ceil_div(bytes, p.at("data_width").get<double>() / 8) +
                              bursts * p.at("address_cycles").get<double>();
        out.push_back({name, "port", cycles / p.at("clock").get<double>()});
    }
}

void memory_stages(const PipelineInputs& in, double frames, std::vector<PipelineStage>& out) {
    if (!in.bus.contains("targets")) return;
    for (const auto& [name, t] : in.bus.at("targets").items()) {
        const nlohmann::json* c = t.is_object() ? component(in.config, name) : nullptr;
        if (!c || !c->contains("transfer_rate")) continue;
        const double bandwidth = c->at("transfer_rate").get<double>() * c->at("data_width").get<double>() / 8 *
                                 c->at("efficiency").get<double>();
        const double bytes = (t.value("bytes_read", 0.0) + t.value("bytes_written", 0.0)) / frames;
        if (bytes > 0) out.push_back({name, "memory", bytes / bandwidth});
    }
}

}  // namespace

std::vector<PipelineStage> pipeline_stages(const PipelineInputs& in, const std::set<std::string>& blocks,
                                           uint64_t frames) {
    std::vector<PipelineStage> out;
    block_stages(in, blocks, out);
    if (frames == 0) return out;
    const double n = double(frames);
    stream_stages(in, n, out);
    dma_stages(in, n, out);
    camera_stages(in, out);
    port_stages(in, n, out);
    memory_stages(in, n, out);
    return out;
}

}  // namespace stereovp
