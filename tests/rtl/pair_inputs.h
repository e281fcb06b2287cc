// Inputs of the two-stream blocks' RTL tests: census codes and disparity maps
// of Aloe crops (through the kernels) and random ones.
#pragma once

#include <cmath>

#include "models/kernels/census.h"
#include "models/kernels/correlation.h"
#include "models/kernels/mean_filter.h"
#include "tests/models/kernels/kernel_test_util.h"

namespace stereovp::rtl_test {

struct CodePair {
    kernels::CensusImage left, right;
};

/// Census codes of an Aloe crop pair (3x3 mean, then the census whose code has
/// `bits` bits), or random codes of `bits` bits when no census window has them.
inline CodePair aloe_codes(int x, int y, int w, int h, int bits) {
    const cv::Mat l = kernels::test::load_aloe("aloeL.jpg"), r = kernels::test::load_aloe("aloeR.jpg");
    EXPECT_FALSE(l.empty() || r.empty()) << "opencv-doc's Aloe images are needed";
    const int n = int(std::lround(std::sqrt(double(bits + 1))));
    CodePair out;
    if (n * n != bits + 1 || n % 2 == 0 || l.empty()) return out;
    const kernels::CensusParams census{n};
    const auto crop = [&](const cv::Mat& m) { return kernels::test::from_mat(m(cv::Rect(x, y, w, h)).clone()); };
    out.left = kernels::census_transform(kernels::mean_filter(crop(l), {3}), census);
    out.right = kernels::census_transform(kernels::mean_filter(crop(r), {3}), census);
    return out;
}

/// Random codes of `bits` bits; `ones` > 0 sets only that many random bits (ties).
inline kernels::CensusImage random_codes(int w, int h, int bits, unsigned seed, int ones = 0) {
    std::mt19937_64 rng(seed);
    kernels::CensusImage img(w, h);
    const uint64_t mask = bits == 64 ? ~0ull : (1ull << bits) - 1;
    for (auto& c : img.pixels) {
        if (ones == 0) {
            c = rng() & mask;
        } else {
            c = 0;
            for (int i = 0; i < ones; ++i) c |= 1ull << (rng() % unsigned(bits));
        }
    }
    return img;
}

}  // namespace stereovp::rtl_test
