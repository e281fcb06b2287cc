#include "platform/pipeline_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>

#include "platform/pipeline_stages.h"

namespace stereovp {

namespace {

// Beyond this the measured rate is not the bound, and the summary says why.
constexpr double kBoundTolerance = 0.01;
// A stage this busy is the one holding the rate.
constexpr double kSaturated = 0.95;

struct Graph {
    std::map<std::string, std::vector<std::string>> next;  // block -> downstream blocks
    std::set<std::string> blocks, sources, sinks;
};

// Frame blocks only: an event block (report kind "events", spiking_stereo) has
// no frames; stderr's event summary reports it.
Graph pipeline_graph(const nlohmann::json& config, const nlohmann::json& components) {
    Graph g;
    for (const auto& c : config.at("components")) {
        const std::string name = c.at("name");
        if (c.value("kind", "") != "hls") continue;
        const auto r = components.find(name);
        if (r != components.end() && r->value("kind", "") == "events") continue;
        g.blocks.insert(name);
    }
    for (const auto& s : config.at("streams")) {
        const std::string from = s.at("from_instance"), to = s.at("to_instance");
        const bool from_block = g.blocks.count(from), to_block = g.blocks.count(to);
        if (from_block && to_block) g.next[from].push_back(to);
        if (!from_block && to_block) g.sources.insert(to);
        if (from_block && !to_block) g.sinks.insert(from);
    }
    return g;
}

// Blocks joined by block-to-block streams run as one pipeline; blocks that meet only
// through memory (a remap writing DDR that a matcher reads) are pipelines of their own,
// each with its own frames.
std::vector<Graph> connected_pipelines(const Graph& g) {
    std::map<std::string, std::string> root;
    for (const auto& b : g.blocks) root[b] = b;
    std::function<std::string(const std::string&)> find = [&](const std::string& b) {
        return root[b] == b ? b : root[b] = find(root[b]);
    };
    for (const auto& [from, tos] : g.next)
        for (const auto& to : tos) root[find(from)] = find(to);
    std::map<std::string, Graph> parts;
    for (const auto& b : g.blocks) {
        Graph& part = parts[find(b)];
        part.blocks.insert(b);
        if (g.sources.count(b)) part.sources.insert(b);
        if (g.sinks.count(b)) part.sinks.insert(b);
        if (auto it = g.next.find(b); it != g.next.end()) part.next[b] = it->second;
    }
    std::vector<Graph> out;
    for (auto& [_, part] : parts)
        if (!part.sources.empty() && !part.sinks.empty()) out.push_back(std::move(part));
    return out;
}

std::string pipeline_name(const Graph& g) {
    std::string name;
    for (const auto& s : g.sinks) name += (name.empty() ? "" : "+") + s;
    return name;
}

// Per-pixel time of every stage (its time per frame over the frame's pixels),
// and the streams between blocks, for the fill below.
struct Rates {
    std::map<std::string, double> stage;                         // block or stream -> s per pixel
    std::map<std::string, std::vector<std::string>> in, out;     // block -> its streams
};

Rates pixel_rates(const nlohmann::json& config, const std::vector<PipelineStage>& stages, double pixels) {
    Rates r;
    for (const auto& s : stages) r.stage[s.name] = pixels > 0 ? s.frame_s / pixels : 0;
    for (const auto& s : config.at("streams")) {
        const std::string name = s.at("from").get<std::string>() + "->" + s.at("to").get<std::string>();
        r.out[s.at("from_instance")].push_back(name);
        r.in[s.at("to_instance")].push_back(name);
    }
    return r;
}

// The pipeline's fill: the sink's last pixel leaves this long after the bottleneck
// has taken its last. Each block holds `lag` pixels of look-ahead (lag_rows lines and
// lag_pixels, e.g. a k x k window's R x W + R, R = (k-1)/2) and
// `depth` cycles: its look-ahead fills at the pace of the slowest stage before it
// and drains at the pace of the slowest after it, whichever is faster, so only
// the blocks beside a slow stage pay for it. Longest source-to-sink chain (a DAG).
double fill_seconds(const Graph& g, const nlohmann::json& components, const Rates& rates) {
    auto rate = [&](const std::string& n) {
        auto it = rates.stage.find(n);
        return it == rates.stage.end() ? 0.0 : it->second;
    };
    std::map<std::string, double> up_memo, down_memo, fill_memo;
    std::function<double(const std::string&)> up = [&](const std::string& b) {
        if (auto it = up_memo.find(b); it != up_memo.end()) return it->second;
        double t = rate(b);
        if (auto it = rates.in.find(b); it != rates.in.end())
            for (const auto& s : it->second) {
                t = std::max(t, rate(s));
                const std::string from = s.substr(0, s.find('.'));
                if (g.blocks.count(from)) t = std::max(t, up(from));
            }
        return up_memo[b] = t;
    };
    std::function<double(const std::string&)> down = [&](const std::string& b) {
        if (auto it = down_memo.find(b); it != down_memo.end()) return it->second;
        double t = rate(b);
        if (auto it = rates.out.find(b); it != rates.out.end())
            for (const auto& s : it->second) {
                t = std::max(t, rate(s));
                const std::string to = s.substr(s.find("->") + 2, s.find('.', s.find("->")) - s.find("->") - 2);
                if (g.blocks.count(to)) t = std::max(t, down(to));
            }
        return down_memo[b] = t;
    };
    std::function<double(const std::string&)> fill = [&](const std::string& b) {
        if (auto it = fill_memo.find(b); it != fill_memo.end()) return it->second;
        double best = 0;
        if (auto it = g.next.find(b); it != g.next.end())
            for (const auto& n : it->second) best = std::max(best, fill(n));
        const auto& r = components.at(b);
        const double clock = r.at("clock_hz").get<double>();
        const double lag = r.at("lag_rows").get<double>() * r.at("width").get<double>() + r.at("lag_pixels").get<double>();
        return fill_memo[b] = lag * std::min(up(b), down(b)) + r.at("depth_cycles").get<double>() / clock + best;
    };
    double best = 0;
    for (const auto& s : g.sources) best = std::max(best, fill(s));
    return best;
}

struct Frame {
    double start = 1e300, done = 0;
};

// Frame i: the first ap_start of any block to the last ap_done of the sinks.
std::vector<Frame> frames_of(const Graph& g, const nlohmann::json& components) {
    std::size_t n = SIZE_MAX;
    for (const auto& s : g.sinks) n = std::min(n, components.at(s).at("frame_log_ps").size());
    if (n == SIZE_MAX) n = 0;
    std::vector<Frame> frames(n);
    for (const auto& b : g.blocks) {
        const auto& log = components.at(b).at("frame_log_ps");
        for (std::size_t i = 0; i < n && i < log.size(); ++i) {
            frames[i].start = std::min(frames[i].start, log[i].at(0).get<double>() * 1e-12);
            if (g.sinks.count(b)) frames[i].done = std::max(frames[i].done, log[i].at(2).get<double>() * 1e-12);
        }
    }
    return frames;
}

nlohmann::json measured(const std::vector<Frame>& f) {
    const std::size_t n = f.size();
    bool overlapped = false;
    double gaps = 0;
    for (std::size_t i = 1; i < n; ++i) {
        overlapped = overlapped || f[i].start < f[i - 1].done;
        if (i >= 2) gaps += std::max(0.0, f[i].start - f[i - 1].done);
    }
    // Steady state: the frames after the first, each from its start to the next one's, so that
    // a period holds one frame's traffic wherever the firmware starts it (DMAs before blocks).
    // With two frames only the second frame's own time is known (no next start).
    const std::size_t counted = n >= 3 ? n - 2 : 1;
    const double frame_s = n >= 3   ? (f[n - 1].start - f[1].start) / double(counted)
                           : n == 2 ? f[1].done - f[1].start
                                    : f[0].done - f[0].start;
    return {{"frames", n},
            {"frames_counted", counted},
            {"steady_state", n >= 2},
            {"start_to_start", n >= 3},
            {"overlapped", overlapped},
            {"frame_s", frame_s},
            {"fps", frame_s > 0 ? 1.0 / frame_s : 0.0},
            {"gap_between_frames_s", n >= 3 ? gaps / double(n - 2) : 0.0},
            {"first_frame_s", f[0].done - f[0].start}};
}

bool streaming(const PipelineStage& s) { return s.kind == "block" || s.kind == "stream" || s.kind == "dma"; }

const PipelineStage* slowest(const std::vector<PipelineStage>& stages, const std::function<bool(const PipelineStage&)>& want) {
    const PipelineStage* best = nullptr;
    for (const auto& s : stages)
        if (want(s) && (!best || s.frame_s > best->frame_s)) best = &s;
    return best;
}

// Frames one at a time (the firmware waits for each) also pay the fill on the streaming
// path; a port or memory serves a frame's bytes whenever they come, so it bounds the
// period alone, and so does a camera, whose period holds its blanking, in which
// the fill of a pipeline that keeps up with it passes.
nlohmann::json analytic(const std::vector<PipelineStage>& stages, double fill_s, bool overlapped) {
    const PipelineStage* stream = slowest(stages, [](const PipelineStage& s) { return streaming(s); });
    const PipelineStage* memory = slowest(stages, [](const PipelineStage& s) { return !streaming(s) && s.kind != "camera"; });
    const PipelineStage* camera = slowest(stages, [](const PipelineStage& s) { return s.kind == "camera"; });
    const double stream_only_s = stream ? stream->frame_s : 0, memory_s = memory ? memory->frame_s : 0;
    const double camera_s = camera ? camera->frame_s : 0;
    const double stream_s = overlapped ? stream_only_s : stream_only_s + fill_s;
    const bool memory_bound = memory_s > stream_s && memory_s >= camera_s;
    const bool camera_bound = camera_s > stream_s && camera_s > memory_s;
    const PipelineStage* bound = camera_bound ? camera : memory_bound ? memory : stream;
    const double frame_s = std::max({stream_s, memory_s, camera_s});
    const double slowest_s = std::max({stream_only_s, memory_s, camera_s});
    return {{"bound_by", bound ? bound->name : ""},
            {"stage_frame_s", bound ? bound->frame_s : 0.0},
            {"fill_s", fill_s},
            {"frame_s", frame_s},
            {"fps", frame_s > 0 ? 1.0 / frame_s : 0.0},
            {"throughput_fps", slowest_s > 0 ? 1.0 / slowest_s : 0.0},
            {"includes_fill", !overlapped && !memory_bound && !camera_bound}};
}

}  // namespace

nlohmann::json pipeline_report(const PipelineInputs& in) {
    const Graph all = pipeline_graph(in.config, in.components);
    const std::vector<Graph> parts = connected_pipelines(all);
    if (parts.empty()) return nlohmann::json::object();
    // The headline: of the pipelines that ran the most frames (set-up work such as
    // building maps runs fewer), the slowest; the others are listed beside it.
    const Graph* headline = nullptr;
    std::vector<Frame> frames;
    double headline_period = -1;
    nlohmann::json pipelines = nlohmann::json::array();
    for (const Graph& part : parts) {
        std::vector<Frame> f = frames_of(part, in.components);
        nlohmann::json entry = {{"name", pipeline_name(part)},
                                {"blocks", std::vector<std::string>(part.blocks.begin(), part.blocks.end())},
                                {"frames", f.size()}};
        double period = 0;
        if (!f.empty()) {
            entry["measured"] = measured(f);
            period = entry["measured"]["frame_s"];
        }
        pipelines.push_back(entry);
        if (!headline || f.size() > frames.size() || (f.size() == frames.size() && period > headline_period)) {
            headline = &part;
            frames = std::move(f);
            headline_period = period;
        }
    }
    const Graph& g = *headline;
    const auto& any = in.components.at(*g.sources.begin());
    nlohmann::json out = {{"width", any.at("width")}, {"height", any.at("height")}};
    out["name"] = pipeline_name(g);
    if (parts.size() > 1) out["pipelines"] = pipelines;
    out["frames"] = frames.size();
    bool started = false;
    for (const auto& b : all.blocks) {
        const auto& r = in.components.at(b);
        started = started || r.at("rejected_starts").get<uint64_t>() > 0 || r.value("running", false) ||
                  r.at("frames").get<uint64_t>() > 0;
    }
    out["started"] = started;
    // A camera cannot wait: what its FIFO lost is missing from the frames.
    for (const auto& [name, r] : in.components.items())
        if (r.is_object() && r.contains("fifo") && r.at("fifo").at("pixels_lost").get<uint64_t>() > 0)
            out["lost_pixels"][name] = r.at("fifo").at("pixels_lost");
    if (frames.empty()) return out;  // no frame completed: no rate to report
    out["measured"] = measured(frames);
    const double period = out["measured"]["frame_s"];
    const std::vector<PipelineStage> stages = pipeline_stages(in, all.blocks, frames.size());
    const double pixels = out["width"].get<double>() * out["height"].get<double>();
    const Rates rates = pixel_rates(in.config, stages, pixels);
    out["analytic"] = analytic(stages, fill_seconds(g, in.components, rates), out["measured"]["overlapped"]);
    nlohmann::json list = nlohmann::json::array();
    const PipelineStage* critical = nullptr;
    for (const auto& s : stages) {
        list.push_back({{"name", s.name}, {"kind", s.kind}, {"frame_s", s.frame_s},
                        {"utilisation", period > 0 ? s.frame_s / period : 0.0}});
        if (!critical || s.frame_s > critical->frame_s) critical = &s;
    }
    out["stages"] = list;
    out["critical_stage"] = critical ? critical->name : "";
    const double bound = out["analytic"]["fps"], fps = out["measured"]["fps"];
    const double shortfall = bound > 0 ? (bound - fps) / bound : 0;
    out["below_bound"] = shortfall;
    if (shortfall > kBoundTolerance) {
        // A saturated stage holds the rate; otherwise the time goes between frames or in the fill.
        const double utilisation = critical && period > 0 ? critical->frame_s / period : 0;
        if (utilisation >= kSaturated) out["bottleneck"] = critical->name;
        else if (out["measured"]["gap_between_frames_s"].get<double>() > kBoundTolerance * period)
            out["bottleneck"] = "firmware between frames";
        else out["bottleneck"] = "pipeline latency";
    }
    if (out.contains("lost_pixels") && !out.contains("bottleneck")) out["bottleneck"] = "camera FIFO overflow";
    return out;
}

namespace {
std::string lost_text(const nlohmann::json& p) {
    std::string text;
    if (!p.contains("lost_pixels")) return text;
    for (const auto& [name, n] : p.at("lost_pixels").items())
        text += "; " + name + " LOST " + std::to_string(n.get<uint64_t>()) +
                " pixels (its cross-clock FIFO overflowed: frames are incomplete)";
    return text;
}
}  // namespace

std::string pipeline_summary(const nlohmann::json& p) {
    if (p.empty()) return {};
    char buf[600];
    const int w = p.at("width"), h = p.at("height");
    if (p.at("frames").get<uint64_t>() == 0) {
        if (!p.value("started", false)) return {};  // the firmware never ran the pipeline
        std::snprintf(buf, sizeof buf, "pipeline %dx%d: no frame completed", w, h);
        return buf + lost_text(p) + "\n";
    }
    const auto& m = p.at("measured");
    const auto& a = p.at("analytic");
    std::string line;
    std::snprintf(buf, sizeof buf, "pipeline %dx%d: %.1f fps measured (%.3f ms/frame, %s)", w, h,
                  m.at("fps").get<double>(), m.at("frame_s").get<double>() * 1e3,
                  m.at("steady_state").get<bool>() ? "steady state" : "one frame only");
    line = buf;
    std::snprintf(buf, sizeof buf, "; bound %.1f fps (%s %.3f ms", a.at("fps").get<double>(),
                  a.at("bound_by").get<std::string>().c_str(), a.at("stage_frame_s").get<double>() * 1e3);
    line += buf;
    if (a.at("includes_fill").get<bool>()) {
        std::snprintf(buf, sizeof buf, " + %.1f us fill", a.at("fill_s").get<double>() * 1e6);
        line += buf;
    }
    line += ")";
    if (p.contains("bottleneck")) {
        std::snprintf(buf, sizeof buf, "; %.1f%% below the bound: bottleneck %s",
                      p.at("below_bound").get<double>() * 100, p.at("bottleneck").get<std::string>().c_str());
    } else {
        double u = 0;
        for (const auto& s : p.at("stages"))
            if (s.at("name") == p.at("critical_stage")) u = s.at("utilisation");
        std::snprintf(buf, sizeof buf, "; critical stage %s (%.1f%% busy)", p.at("critical_stage").get<std::string>().c_str(),
                      u * 100);
    }
    return line + buf + lost_text(p) + "\n";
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
