// stereovp-crossb-reference LEFT RIGHT OUT [--stage match|refine] [--OPTION N ...]
//
// The cross-based support-region design with tophat's frame-level kernels
// (models/kernels crossb_*) on one image pair: the golden output the VP's
// disparity map must equal (tests/integration/test_crossb.py) and the stages
// of the accuracy ablation (bench/adsw_aloe.py --design crossb). --stage match
// writes the matcher's left-reference map before any refinement. Options and
// defaults are crossb_stereo's on configs/crossb_640x480.yaml:
// --tophat-radius 3 --max-arm 15 --tau 20 --tophat-weight 1
// --max-disparity 64 --delta 2.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "models/kernels/crossb_matching.h"
#include "models/kernels/crossb_preprocess.h"
#include "models/kernels/crossb_refine.h"
#include "tools/reference_io.h"

namespace {

constexpr const char* kTool = "stereovp-crossb-reference";

struct Settings {
    int tophat_radius = 3, max_arm = 15, tau = 20, tophat_weight = 1, max_disparity = 64, delta = 2;
    bool refined = true;
};

bool set(Settings& s, const std::string& name, const std::string& value) {
    if (name == "--stage") {
        if (value != "match" && value != "refine") return false;
        s.refined = value == "refine";
        return true;
    }
    int* const target = name == "--tophat-radius"   ? &s.tophat_radius
                        : name == "--max-arm"       ? &s.max_arm
                        : name == "--tau"           ? &s.tau
                        : name == "--tophat-weight" ? &s.tophat_weight
                        : name == "--max-disparity" ? &s.max_disparity
                        : name == "--delta"         ? &s.delta
                                                    : nullptr;
    if (!target) return false;
    *target = std::atoi(value.c_str());
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 4 || argc % 2 != 0) {
        std::fprintf(stderr, "usage: %s LEFT RIGHT OUT [--stage match|refine] [--OPTION N ...]\n", kTool);
        return 2;
    }
    Settings s;
    for (int i = 4; i + 1 < argc; i += 2) {
        if (!set(s, argv[i], argv[i + 1])) {
            std::fprintf(stderr, "%s: unknown option or value '%s %s'\n", kTool, argv[i], argv[i + 1]);
            return 2;
        }
    }
    namespace k = stereovp::kernels;
    const auto [left, right] = stereovp::tools::read_pair(kTool, argv[1], argv[2]);
    try {
        const auto pre = k::CrossbPreprocessParams::with_radius(s.tophat_radius);
        auto match = k::CrossbMatchingParams::with_arm(s.max_arm);
        match.tau = s.tau;
        match.tophat_weight = s.tophat_weight;
        match.max_disparity = s.max_disparity;
        auto refine = k::CrossbRefineParams::with_arm(s.max_arm);
        refine.tau = s.tau;
        refine.max_disparity = s.max_disparity;
        refine.delta = s.delta;
        const k::CrossDisparities maps = k::crossb_match(k::crossb_preprocess(left, pre), k::crossb_preprocess(right, pre), match);
        k::Image8 out(left.width, left.height);
        if (s.refined) {
            out = k::crossb_refine(maps.left, maps.right, refine);
        } else {
            for (std::size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i] = static_cast<std::uint8_t>(maps.left.pixels[i]);
        }
        stereovp::tools::write_grey(kTool, argv[3], out);
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "%s: %s\n", kTool, e.what());
        return 2;
    }
    return 0;
}
