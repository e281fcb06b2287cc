#include "platform/pipeline_report.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>
#include <set>

namespace stereovp {

namespace {

struct Graph {
    std::map<std::string, std::vector<std::string>> next;  // block -> downstream blocks
    std::set<std::string> blocks, sources, sinks;
};

Graph pipeline_graph(const nlohmann::json& config) {
    Graph g;
    std::map<std::string, std::string> kind;
    for (const auto& c : config.at("components")) kind[c.at("name")] = c.value("kind", "");
    for (const auto& [name, k] : kind)
        if (k == "hls") g.blocks.insert(name);
    for (const auto& s : config.at("streams")) {
        const std::string from = s.at("from_instance"), to = s.at("to_instance");
        const bool from_block = g.blocks.count(from), to_block = g.blocks.count(to);
        if (from_block && to_block) g.next[from].push_back(to);
        if (!from_block && to_block) g.sources.insert(to);
        if (from_block && !to_block) g.sinks.insert(from);
    }
    return g;
}

double seconds(const nlohmann::json& block, const char* key) { return block.at(key).get<double>() * 1e-12; }

}  // namespace

nlohmann::json pipeline_report(const nlohmann::json& config, const nlohmann::json& components) {
    const Graph g = pipeline_graph(config);
    if (g.blocks.empty() || g.sources.empty() || g.sinks.empty()) return nlohmann::json::object();
    auto latency_s = [&](const std::string& b) {
        const auto& r = components.at(b);
        return r.at("first_pixel_latency_cycles").get<double>() / r.at("clock_hz").get<double>();
    };
    // Longest fill from `b` to any sink (the graph is a DAG: streams run downstream).
    std::map<std::string, double> memo;
    std::function<double(const std::string&)> fill = [&](const std::string& b) {
        if (auto it = memo.find(b); it != memo.end()) return it->second;
        double best = 0;
        if (auto it = g.next.find(b); it != g.next.end())
            for (const auto& n : it->second) best = std::max(best, fill(n));
        return memo[b] = latency_s(b) + best;
    };
    double fill_s = 0, stream_s = 0, first_in = 1e300, last_done = 0, first_start = 1e300;
    uint64_t frames = 0;
    for (const auto& s : g.sources) {
        fill_s = std::max(fill_s, fill(s));
        first_in = std::min(first_in, seconds(components.at(s), "last_first_input_ps"));
        first_start = std::min(first_start, seconds(components.at(s), "first_start_ps"));
    }
    for (const auto& b : g.blocks) stream_s = std::max(stream_s, components.at(b).at("frame_time_s").get<double>());
    for (const auto& s : g.sinks) {
        last_done = std::max(last_done, seconds(components.at(s), "last_done_ps"));
        frames = std::max<uint64_t>(frames, components.at(s).at("frames").get<uint64_t>());
    }
    const auto& any = components.at(*g.sources.begin());
    nlohmann::json out = {{"width", any.at("width")},
                          {"height", any.at("height")},
                          {"frames", frames},
                          {"accelerator_frame_s", stream_s},
                          {"fill_s", fill_s},
                          {"accelerator_latency_s", stream_s + fill_s},
                          {"fps", stream_s > 0 ? 1.0 / stream_s : 0.0},
                          {"single_frame_fps", stream_s + fill_s > 0 ? 1.0 / (stream_s + fill_s) : 0.0}};
    if (frames > 0) {
        out["measured_frame_s"] = last_done - first_in;
        const double e2e = (last_done - first_start) / double(frames);
        out["end_to_end_frame_s"] = e2e;
        out["end_to_end_fps"] = e2e > 0 ? 1.0 / e2e : 0.0;
    }
    return out;
}

std::string pipeline_summary(const nlohmann::json& p) {
    if (p.empty()) return {};
    char buf[400];
    int n = std::snprintf(buf, sizeof buf,
                          "pipeline %dx%d: accelerator %.3f ms/frame + %.1f us fill = %.1f fps (%.1f fps single frame)",
                          p.at("width").get<int>(), p.at("height").get<int>(), p.at("accelerator_frame_s").get<double>() * 1e3,
                          p.at("fill_s").get<double>() * 1e6, p.at("fps").get<double>(),
                          p.at("single_frame_fps").get<double>());
    if (p.contains("end_to_end_fps") && n > 0 && n < int(sizeof buf))
        std::snprintf(buf + n, sizeof buf - n, "; measured %.3f ms; end-to-end %.3f ms/frame = %.1f fps over %llu frames",
                      p.at("measured_frame_s").get<double>() * 1e3, p.at("end_to_end_frame_s").get<double>() * 1e3,
                      p.at("end_to_end_fps").get<double>(), static_cast<unsigned long long>(p.at("frames").get<uint64_t>()));
    return std::string(buf) + "\n";
}

std::string bus_headline(const nlohmann::json& bus) {
    const double elapsed = bus.value("elapsed_ps", 0.0) * 1e-12;
    if (elapsed <= 0 || !bus.contains("links")) return {};
    std::string line;
    char buf[200];
    for (const auto& [name, t] : bus.at("targets").items()) {
        if (!t.is_object()) continue;
        const double bytes = t.value("bytes_read", 0.0) + t.value("bytes_written", 0.0);
        std::snprintf(buf, sizeof buf, "%s%s %.1f MB/s", line.empty() ? "" : ", ", name.c_str(), bytes / elapsed / 1e6);
        line += buf;
    }
    std::string busiest;
    double busy = -1;
    for (const auto& [name, l] : bus.at("links").items())
        if (l.is_object() && l.value("busy_fraction", 0.0) > busy) busy = l.value("busy_fraction", 0.0), busiest = name;
    if (busiest.empty()) return {};
    const auto& l = bus.at("links").at(busiest);
    std::snprintf(buf, sizeof buf, "; busiest port %s %.1f%% busy, wait mean %.1f ns, max %.1f ns", busiest.c_str(),
                  busy * 100, l.value("wait_mean_ps", 0.0) / 1e3, l.value("wait_max_ps", 0.0) / 1e3);
    return "bus: " + line + buf + "\n";
}

}  // namespace stereovp
