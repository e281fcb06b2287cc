// stereovp-census-reference LEFT RIGHT OUT [--delta N] [--max-disparity D] [--repeat R]
//
// The census pipeline's frame-level kernels (models/kernels CensusPipeline) on
// one image pair: the golden output the VP's disparity map must equal, and the
// "kernels alone" side of the speed comparison (prints wall time per frame).
// Defaults match sw/apps/census_stereo on configs/census_640x480.yaml: D = 64,
// delta = 2, 3x3 mean and median, 7x7 census.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "models/kernels/pipeline.h"

namespace {

stereovp::kernels::Image8 read_grey(const char* path) {
    cv::Mat m = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (m.empty()) {
        std::fprintf(stderr, "stereovp-census-reference: cannot read image '%s'\n", path);
        std::exit(2);
    }
    stereovp::kernels::Image8 img(m.cols, m.rows);
    for (int y = 0; y < m.rows; ++y) std::copy(m.ptr(y), m.ptr(y) + m.cols, img.row(y));
    return img;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 4) {
        std::fprintf(stderr, "usage: stereovp-census-reference LEFT RIGHT OUT [--delta N] [--max-disparity D] [--repeat R]\n");
        return 2;
    }
    stereovp::kernels::PipelineParams p;
    int repeat = 1;
    for (int i = 4; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        const int v = std::atoi(argv[i + 1]);
        if (a == "--delta") p.lr_delta = v;
        else if (a == "--max-disparity") p.max_disparity = v;
        else if (a == "--repeat") repeat = v < 1 ? 1 : v;
        else {
            std::fprintf(stderr, "stereovp-census-reference: unknown option '%s'\n", a.c_str());
            return 2;
        }
    }
    const auto left = read_grey(argv[1]);
    const auto right = read_grey(argv[2]);
    if (left.width != right.width || left.height != right.height) {
        std::fprintf(stderr, "stereovp-census-reference: the images differ in size\n");
        return 2;
    }
    stereovp::kernels::CensusPipeline pipeline(p);
    pipeline.run(left, right);  // warm-up: allocates the buffers
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < repeat; ++i) pipeline.run(left, right);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeat;
    const auto& d = pipeline.run(left, right);
    cv::Mat out(d.height, d.width, CV_8UC1, const_cast<uint8_t*>(d.pixels.data()));
    if (!cv::imwrite(argv[3], out)) {
        std::fprintf(stderr, "stereovp-census-reference: cannot write '%s'\n", argv[3]);
        return 2;
    }
    std::printf("kernels: %dx%d %.3f ms per frame (%d frames)\n", d.width, d.height, s * 1e3, repeat);
    return 0;
}
