#include "platform/record_events.h"

#include <cstdio>

#include "models/common/component.h"
#include "models/periph/dvs_scene.h"
#include "platform/config.h"
#include "platform/image_io.h"
#include "platform/output_file.h"

namespace stereovp {

namespace {

const nlohmann::json& find_source(const nlohmann::json& config, const RecordEventsArgs& a) {
    std::vector<const nlohmann::json*> sources;
    std::string names;
    for (const auto& c : config.at("components")) {
        if (c.at("type") != model::dvs_stereo::type) continue;
        sources.push_back(&c);
        names += (names.empty() ? "" : ", ") + c.at("name").get<std::string>();
    }
    if (sources.empty()) throw InputError(a.config + ": no dvs_stereo component to record");
    if (a.component.empty()) {
        if (sources.size() > 1) throw InputError(a.config + ": several dvs_stereo components (" + names + "): name one with -c");
        return *sources.front();
    }
    for (const auto* c : sources)
        if (c->at("name") == a.component) return *c;
    throw InputError("-c " + a.component + ": not a dvs_stereo component of " + a.config + " (" + names + ")");
}

}  // namespace

int record_events(const RecordEventsArgs& a) {
    check_output_path("-o", a.output);
    const nlohmann::json config = load_config(a.config, a.sets);
    const nlohmann::json& cfg = find_source(config, a);
    const std::string name = cfg.at("name");
    DvsRecording rec;
    try {
        rec = dvs_recording(model::dvs_stereo::from_config(cfg), decode_grey);
    } catch (const ConfigEntryError& e) {  // located as the platform's builder locates it
        throw InputError(cfg.value("_loc", std::string("config")) + ": error: components." + name + "." + e.key() +
                         ": " + e.what());
    }
    try {
        kernels::aer::write_recording(a.output, rec.recording);
    } catch (const std::exception& e) {
        throw InputError("-o " + a.output + ": " + e.what());
    }
    std::size_t left = 0;
    for (const auto& e : rec.recording.events) left += e.eye == kernels::aer::Eye::left;
    std::fprintf(stderr, "record-events: %s: %s scene, %dx%d, %llu us: %zu events (%zu left, %zu right)%s -> %s\n",
                 name.c_str(), rec.scene.at("scene").get<std::string>().c_str(), rec.recording.width,
                 rec.recording.height, static_cast<unsigned long long>(rec.duration_us), rec.recording.events.size(),
                 left, rec.recording.events.size() - left,
                 rec.recording.has_ground_truth ? " with ground truth" : "", a.output.c_str());
    return 0;
}

}  // namespace stereovp
