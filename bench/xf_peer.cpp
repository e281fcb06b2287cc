// xf_peer LEFT RIGHT --algo bm|sgbm [--ndisp N] [--window W] [--uniqueness U] [--texture T]
//         [--p1 P] [--p2 P] [--gt GT] [--vp DISPARITY.png] [--repeat R]
//
// OpenCV's peer of the VP's matcher on the same (rectified) pair, one
// thread: cv::StereoBM with xf's settings (x-Sobel prefilter, cap 31, speckle
// filter and left-right check off) or cv::StereoSGBM (MODE_SGBM, 5x5, the
// same P1/P2). Prints its wall time per frame (best of R); with --gt the
// accuracy of OpenCV and, with --vp, of the VP's disparity map (the one
// metric, tools/eval: bad-1, bad-2, density, within-10); with --vp and bm the
// share of pixels where the VP's Q12.4 map equals OpenCV's (invalid: xf 0,
// OpenCV -16) and is within 1 px, and the rows the differences fall on.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tools/eval.h"

namespace {

[[noreturn]] void fail(const std::string& what) {
    std::fprintf(stderr, "xf_peer: %s\n", what.c_str());
    std::exit(2);
}

cv::Mat read(const std::string& path, int flags) {
    cv::Mat m = cv::imread(path, flags);
    if (m.empty()) fail("cannot read '" + path + "'");
    return m;
}

void print_eval(const char* who, const cv::Mat& disp, double scale, const cv::Mat& gt_full, std::vector<double> invalid) {
    stereovp::eval::EvalOptions opt;
    opt.scale_estimate = scale;
    opt.invalid_estimate = std::move(invalid);
    cv::Mat gt = gt_full;
    if (gt.size() != disp.size()) {
        opt.scale_gt = double(disp.cols) / gt.cols;
        gt = stereovp::eval::resize_ground_truth(gt_full, disp.size());
    }
    std::printf("%s: %s\n", who, stereovp::eval::format_result(stereovp::eval::evaluate(disp, gt, opt)).c_str());
}

// Equal and within 1 px (16 units) between xf's Q12.4 (0 invalid) and OpenCV's (-16 invalid).
void print_agreement(const cv::Mat& vp, const cv::Mat& cv16, int window) {
    const int r = window / 2;
    long equal = 0, near = 0, total = 0, differ_edge_rows = 0, differ = 0;
    for (int y = 0; y < vp.rows; ++y)
        for (int x = 0; x < vp.cols; ++x) {
            const int a = vp.at<uint16_t>(y, x), b = std::max<int>(cv16.at<short>(y, x), 0);
            ++total;
            equal += a == b;
            near += (a == 0) == (b == 0) && std::abs(a - b) <= 16;
            if (a != b) {
                ++differ;
                differ_edge_rows += y == r || y == vp.rows - 1 - r;
            }
        }
    std::printf("vp vs opencv: equal %.3f%%, within 1 px %.3f%% of %ld pixels; of the %ld differing, %ld on rows %d "
                "and %d (the prefilter's edge rows)\n",
                100.0 * equal / total, 100.0 * near / total, total, differ, differ_edge_rows, r, vp.rows - 1 - r);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) fail("usage: xf_peer LEFT RIGHT --algo bm|sgbm [--option V]...");
    std::map<std::string, std::string> o = {{"--algo", "bm"}, {"--ndisp", "160"}, {"--window", "15"},
                                            {"--uniqueness", "15"}, {"--texture", "10"}, {"--p1", "20"},
                                            {"--p2", "40"}, {"--gt", ""}, {"--vp", ""}, {"--repeat", "1"}};
    for (int i = 3; i < argc; i += 2) {
        if (!o.count(argv[i]) || i + 1 >= argc) fail(std::string("bad option '") + argv[i] + "'");
        o[argv[i]] = argv[i + 1];
    }
    const cv::Mat left = read(argv[1], cv::IMREAD_GRAYSCALE), right = read(argv[2], cv::IMREAD_GRAYSCALE);
    const int ndisp = std::atoi(o["--ndisp"].c_str()), window = std::atoi(o["--window"].c_str());
    const bool bm = o["--algo"] == "bm";
    if (!bm && o["--algo"] != "sgbm") fail("--algo: expected bm or sgbm");
    cv::setNumThreads(1);
    cv::Ptr<cv::StereoMatcher> matcher;
    if (bm) {
        auto b = cv::StereoBM::create(ndisp, window);
        b->setPreFilterType(cv::StereoBM::PREFILTER_XSOBEL);
        b->setPreFilterCap(31);
        b->setUniquenessRatio(std::atoi(o["--uniqueness"].c_str()));
        b->setTextureThreshold(std::atoi(o["--texture"].c_str()));
        b->setSpeckleWindowSize(0);
        b->setDisp12MaxDiff(-1);
        matcher = b;
    } else {
        matcher = cv::StereoSGBM::create(0, ndisp, 5, std::atoi(o["--p1"].c_str()), std::atoi(o["--p2"].c_str()));
    }
    cv::Mat disp;
    double best = 1e300;
    for (int i = 0; i < std::max(1, std::atoi(o["--repeat"].c_str())); ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        matcher->compute(left, right, disp);
        best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::printf("opencv %s %dx%d, %d disparities, 1 thread: %.1f ms per frame\n", bm ? "StereoBM" : "StereoSGBM",
                left.cols, left.rows, ndisp, best);
    cv::Mat vp;
    if (!o["--vp"].empty()) vp = read(o["--vp"], cv::IMREAD_UNCHANGED);
    if (!o["--gt"].empty()) {
        const cv::Mat gt = read(o["--gt"], cv::IMREAD_UNCHANGED);
        print_eval(bm ? "opencv StereoBM" : "opencv StereoSGBM", disp, 1.0 / 16, gt, {});
        if (!vp.empty()) print_eval(bm ? "vp stereo_bm" : "vp sgbm", vp, bm ? 1.0 / 16 : 1.0, gt, bm ? std::vector<double>{0} : std::vector<double>{});
    }
    if (bm && !vp.empty()) {
        if (vp.size() != disp.size() || vp.type() != CV_16U) fail("--vp: expected a 16-bit map of the pair's size");
        print_agreement(vp, disp, window);
    }
    return 0;
}
