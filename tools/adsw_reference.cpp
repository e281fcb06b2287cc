// stereovp-adsw-reference LEFT RIGHT OUT [--stage match|refine] [--OPTION N ...]
//
// The mini-census + segmentation-based ADSW design's frame-level kernels
// (models/kernels adsw_*) on one image pair: the golden output the VP's
// disparity map must equal (tests/integration/test_adsw.py) and the stages of
// the accuracy ablation (bench/adsw_aloe.py). --stage match writes the
// matcher's left-reference map before any refinement. Options and defaults
// are adsw_stereo's on configs/adsw_640x480.yaml: --mad-low 4 --mad-high 12
// --window 11 --max-disparity 64 --weight-limit 3 --spatial-shift 2 --vote 25
// --delta 2 --seg-tolerance 1 --min-votes 1.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "models/kernels/adsw_matching.h"
#include "models/kernels/adsw_preprocess.h"
#include "models/kernels/adsw_refine.h"
#include "tools/reference_io.h"

namespace {

constexpr const char* kTool = "stereovp-adsw-reference";

struct Settings {
    stereovp::kernels::AdswPreprocessParams pre;
    stereovp::kernels::AdswMatchingParams match;
    stereovp::kernels::AdswRefineParams refine;
    bool refined = true;
};

bool set(Settings& s, const std::string& name, const std::string& value) {
    if (name == "--stage") {
        if (value != "match" && value != "refine") return false;
        s.refined = value == "refine";
        return true;
    }
    const int v = std::atoi(value.c_str());
    int* const target = name == "--mad-low"         ? &s.pre.mad_low
                        : name == "--mad-high"      ? &s.pre.mad_high
                        : name == "--window"        ? &s.match.size
                        : name == "--weight-limit"  ? &s.match.weight_limit
                        : name == "--spatial-shift" ? &s.match.spatial_shift
                        : name == "--vote"          ? &s.refine.size
                        : name == "--delta"         ? &s.refine.delta
                        : name == "--seg-tolerance" ? &s.refine.seg_tolerance
                        : name == "--min-votes"     ? &s.refine.min_votes
                                                    : nullptr;
    if (name == "--max-disparity") {
        s.match.max_disparity = s.refine.max_disparity = v;
        return true;
    }
    if (!target) return false;
    *target = v;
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
        const k::AdswDisparities maps = k::adsw_match(k::adsw_preprocess(left, s.pre), k::adsw_preprocess(right, s.pre), s.match);
        k::Image8 out(left.width, left.height);
        if (s.refined) {
            out = k::adsw_refine(maps.left, maps.right, s.refine);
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
