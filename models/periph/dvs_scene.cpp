#include "models/periph/dvs_scene.h"

#include <algorithm>
#include <exception>
#include <tuple>

#include "models/common/component.h"
#include "models/kernels/stereo_dvs.h"

namespace stereovp {

namespace aer = kernels::aer;

namespace {

constexpr std::uint64_t kPsPerUs = 1000000;
constexpr std::uint64_t kDefaultDurationPs = 100 * 1000 * kPsPerUs;  // 100 ms, the kernels' default
// The saccade scene at the size docs/FIDELITY.md scores it: Aloe's largest
// disparity (211 px at 1282 wide) becomes 26, inside a D = 31 network.
constexpr int kSaccadeWidth = 160, kSaccadeHeight = 139;

kernels::Image8 decode_key(const ImageDecoder& decode, const std::string& key, const std::string& file) {
    if (!decode) throw ConfigEntryError(key, "this program cannot decode images");
    kernels::Image8 img;
    try {
        img.pixels = decode(file, img.width, img.height);
    } catch (const std::exception& e) {
        throw ConfigEntryError(key, e.what());
    }
    return img;
}

std::string size_text(const kernels::Image8& img) { return std::to_string(img.width) + "x" + std::to_string(img.height); }

DvsRecording rds(const model::dvs_stereo::Params& p) {
    kernels::RdsParams r;
    r.width = p.width ? p.width : r.width;
    r.height = p.height ? p.height : r.height;
    r.seed = std::uint64_t(p.seed);
    r.duration_ps = std::int64_t(p.duration ? p.duration : kDefaultDurationPs);
    r.update_hz = std::uint64_t(p.update_hz);
    r.flip_probability = p.flip_probability;
    r.readout_rate = std::uint64_t(p.readout_rate);
    DvsRecording out;
    out.recording = {r.width, r.height, true, kernels::rds_events(r)};
    out.duration_us = std::uint64_t(r.duration_ps) / kPsPerUs;
    out.scene = {{"scene", "rds"},
                 {"seed", r.seed},
                 {"update_hz", r.update_hz},
                 {"flip_probability", r.flip_probability},
                 {"background_disparity", r.background},
                 {"cube_disparities", {r.cube_far, r.cube_near}},
                 {"readout_rate", r.readout_rate}};
    return out;
}

DvsRecording saccade(const model::dvs_stereo::Params& p, const ImageDecoder& decode) {
    const int w = p.width ? p.width : kSaccadeWidth, h = p.height ? p.height : kSaccadeHeight;
    const kernels::Image8 left = decode_key(decode, "left", p.left), right = decode_key(decode, "right", p.right);
    const kernels::Image8 gt = decode_key(decode, "gt", p.gt);
    if (right.width != left.width || right.height != left.height)
        throw ConfigEntryError("right", p.right + " is " + size_text(right) + ", the left image " + p.left + " " +
                                            size_text(left));
    if (gt.width != left.width || gt.height != left.height)
        throw ConfigEntryError("gt", p.gt + " is " + size_text(gt) + ", the left image " + p.left + " " + size_text(left));
    kernels::SaccadeParams s;
    s.duration_ps = std::int64_t(p.duration ? p.duration : kDefaultDurationPs);
    s.contrast_threshold = p.contrast_threshold;
    s.refractory_ps = std::int64_t(p.refractory);
    s.saccade_amplitude = p.saccade_amplitude;
    s.saccade_ps = std::int64_t(p.saccade_period);
    s.frame_rate = std::uint64_t(p.frame_rate);
    s.readout_rate = std::uint64_t(p.readout_rate);
    DvsRecording out;
    out.recording = {w, h, true,
                     kernels::saccade_events(s, kernels::resize_area(left, w, h), kernels::resize_area(right, w, h),
                                             kernels::resize_ground_truth(gt, w, h))};
    out.duration_us = std::uint64_t(s.duration_ps) / kPsPerUs;
    out.scene = {{"scene", "saccade"},
                 {"left", p.left},
                 {"right", p.right},
                 {"gt", p.gt},
                 {"contrast_threshold", s.contrast_threshold},
                 {"refractory_ps", s.refractory_ps},
                 {"saccade_amplitude", s.saccade_amplitude},
                 {"saccade_period_ps", s.saccade_ps},
                 {"frame_rate", s.frame_rate},
                 {"readout_rate", s.readout_rate}};
    return out;
}

DvsRecording file(const model::dvs_stereo::Params& p) {
    if (p.file.empty()) throw ConfigEntryError("file", "scene file needs an event file: file: REC.svpevt");
    DvsRecording out;
    try {
        out.recording = aer::read_recording(p.file);
    } catch (const std::exception& e) {
        throw ConfigEntryError("file", e.what());
    }
    auto& r = out.recording;
    for (const auto& [key, value, own] : {std::tuple{"width", p.width, r.width}, {"height", p.height, r.height}})
        if (value && value != own)
            throw ConfigEntryError(key, std::string(key) + " " + std::to_string(value) + " is not the " +
                                            std::to_string(own) + " of the sensor that recorded " + p.file);
    // Only the events before a given duration are sent.
    if (p.duration) {
        const std::uint64_t end_us = p.duration / kPsPerUs;
        r.events.erase(std::find_if(r.events.begin(), r.events.end(),
                                    [end_us](const aer::Event& e) { return e.t_us >= end_us; }),
                       r.events.end());
        out.duration_us = end_us;
    } else {
        out.duration_us = r.events.empty() ? 0 : r.events.back().t_us + 1;
    }
    out.scene = {{"scene", "file"}, {"file", p.file}, {"has_ground_truth", r.has_ground_truth}};
    return out;
}

}  // namespace

DvsRecording dvs_recording(const model::dvs_stereo::Params& p, const ImageDecoder& decode) {
    DvsRecording out;
    try {
        out = p.scene == "file" ? file(p) : p.scene == "saccade" ? saccade(p, decode) : rds(p);
    } catch (const ConfigEntryError&) {
        throw;
    } catch (const std::invalid_argument& e) {  // the kernels' checks of their parameters
        throw ConfigEntryError("scene", e.what());
    }
    // A read-out slower than the scene pushes time stamps past its duration; END follows them.
    if (!out.recording.events.empty())
        out.duration_us = std::max(out.duration_us, out.recording.events.back().t_us + 1);
    return out;
}

}  // namespace stereovp
