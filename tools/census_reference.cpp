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

#include "models/kernels/pipeline.h"
#include "tools/reference_io.h"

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
    const auto left = stereovp::tools::read_grey("stereovp-census-reference", argv[1]);
    const auto right = stereovp::tools::read_grey("stereovp-census-reference", argv[2]);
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
    stereovp::tools::write_grey("stereovp-census-reference", argv[3], d);
    std::printf("kernels: %dx%d %.3f ms per frame (%d frames)\n", d.width, d.height, s * 1e3, repeat);
    return 0;
}
