// stereovp-xf-reference LEFT RIGHT CALIB OUTDIR [--algo bm|sgbm] [--ndisp N] [--window W]
//     [--directions R] [--win-rows N] [--dist-coeffs N] [--pre-filter-cap C] [--min-disparity D]
//     [--uniqueness U] [--texture T] [--p1 P] [--p2 P] [--max-width W] [--max-height H] [--repeat R]
//     [--format png|pgm]
//
// The thesis system's frame-level kernels (models/kernels) on one image pair,
// fed as sw/apps/xf_stereo feeds the blocks: the calibration block's words
// (sw/lib, the firmware's own conversion), rectify_map, bilinear remap, then
// StereoBM or SGBM. Writes OUTDIR/rect_left.png, rect_right.png and
// disparity.png (StereoBM: 16-bit Q12.4; SGBM: 8-bit; --format pgm: the same
// as .pgm, byte for byte what `stereovp run --dump ...:pgm8|pgm16` writes), the golden output the
// VP's buffers must equal, and prints the wall time per frame of the remap
// pair and the matcher (the "kernels alone" side of the speed comparison).
// Defaults: the configs/zu9eg_xf_*_1080p.yaml blocks and xf_stereo's registers.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "models/kernels/rectify_map.h"
#include "models/kernels/remap.h"
#include "models/kernels/sgbm.h"
#include "models/kernels/stereo_bm.h"
#include "sw/lib/stereo_calibration.h"
#include "tools/reference_io.h"

namespace {

using namespace stereovp::kernels;

[[noreturn]] void fail(const std::string& what) {
    std::fprintf(stderr, "stereovp-xf-reference: %s\n", what.c_str());
    std::exit(2);
}

stereo_calib_t read_calibration(const std::string& path) {
    stereo_calib_t c{};
    std::ifstream in(path, std::ios::binary);
    if (!in.read(reinterpret_cast<char*>(&c), sizeof c) || !stereo_calib_valid(&c, 8192, 8192))
        fail(path + ": not a calibration block (stereovp calibrate --params)");
    return c;
}

template <typename T>
void write_image(const Image<T>& img, const std::string& path) {
    cv::Mat m(img.height, img.width, sizeof(T) == 1 ? CV_8U : CV_16U);
    for (int y = 0; y < img.height; ++y) std::copy(img.row(y), img.row(y) + img.width, m.ptr<T>(y));
    if (!cv::imwrite(path, m)) fail("cannot write " + path);
}

RectifyMaps maps_of(const stereo_calib_t& c, int side, std::map<std::string, int>& opt, int width, int height) {
    RectifyMapInputs in;
    if (!stereo_rectify_words(&c.camera[side], c.dist_coeffs, 20, in.camera, in.dist, in.inv_rotation))
        fail("camera " + std::to_string(side) + ": P R is singular");
    RectifyMapParams mp;
    mp.dist_coeffs = opt["--dist-coeffs"];
    mp.max_width = opt["--max-width"], mp.max_height = opt["--max-height"];  // the maps' integer bits
    return rectify_map(in, mp, width, height);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 5) fail("usage: stereovp-xf-reference LEFT RIGHT CALIB OUTDIR [--algo bm|sgbm] [--option N]...");
    std::map<std::string, int> opt = {{"--ndisp", 160}, {"--window", 15}, {"--directions", 4}, {"--win-rows", 64},
                                      {"--dist-coeffs", 8}, {"--pre-filter-cap", 31}, {"--min-disparity", 0},
                                      {"--uniqueness", 15}, {"--texture", 10}, {"--p1", 20}, {"--p2", 40},
                                      {"--max-width", 1920}, {"--max-height", 1200}, {"--repeat", 1}};
    std::string algo = "bm", format = "png";
    for (int i = 5; i < argc; i += 2) {
        const std::string a = argv[i];
        if (i + 1 >= argc) fail(a + ": missing value");
        if (a == "--algo") algo = argv[i + 1];
        else if (a == "--format") format = argv[i + 1];
        else if (opt.count(a)) opt[a] = std::atoi(argv[i + 1]);
        else fail("unknown option '" + a + "'");
    }
    if (algo != "bm" && algo != "sgbm") fail("--algo " + algo + ": expected bm or sgbm");
    if (format != "png" && format != "pgm") fail("--format " + format + ": expected png or pgm");
    const Image8 left = stereovp::tools::read_grey("stereovp-xf-reference", argv[1]),
                 right = stereovp::tools::read_grey("stereovp-xf-reference", argv[2]);
    const stereo_calib_t calib = read_calibration(argv[3]);
    const std::string out = argv[4];
    try {
        // Once, as the firmware does at start.
        const RectifyMaps ml = maps_of(calib, 0, opt, left.width, left.height);
        const RectifyMaps mr = maps_of(calib, 1, opt, left.width, left.height);
        RemapParams rp;
        rp.win_rows = opt["--win-rows"];
        double best_ms = 1e300;
        Image8 rl, rr;
        Image16 bm;
        Image8 sg;
        for (int rep = 0; rep < std::max(1, opt["--repeat"]); ++rep) {
            const auto t0 = std::chrono::steady_clock::now();
            rl = remap(left, ml.x, ml.y, rp);
            rr = remap(right, mr.x, mr.y, rp);
            if (algo == "bm") {
                StereoBMParams p;
                p.window = opt["--window"], p.num_disparities = opt["--ndisp"];
                p.pre_filter_cap = opt["--pre-filter-cap"], p.min_disparity = opt["--min-disparity"];
                p.uniqueness_ratio = opt["--uniqueness"], p.texture_threshold = opt["--texture"];
                bm = stereo_bm(rl, rr, p);
            } else {
                SgbmParams p;
                p.num_disparities = opt["--ndisp"], p.directions = opt["--directions"];
                p.p1 = opt["--p1"], p.p2 = opt["--p2"];
                sg = sgbm(rl, rr, p);
            }
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            best_ms = std::min(best_ms, ms);
        }
        const std::string ext = "." + format;
        write_image(rl, out + "/rect_left" + ext);
        write_image(rr, out + "/rect_right" + ext);
        if (algo == "bm") write_image(bm, out + "/disparity" + ext);
        else write_image(sg, out + "/disparity" + ext);
        std::printf("stereovp-xf-reference: %s %dx%d: %.2f ms per frame (remap pair and matcher)\n",
                    algo.c_str(), left.width, left.height, best_ms);
    } catch (const std::invalid_argument& e) {
        fail(e.what());
    }
    return 0;
}
