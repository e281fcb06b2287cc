// adsw_matching: both record streams in, both disparity-word streams out,
// through the ADSW matching kernel's line stream. WEIGHT_LIMIT, SPATIAL_SHIFT
// and MAX_DISPARITY are latched at ap_start. The right-reference map looks
// max_disparity pixels ahead in the left image, so an output pixel waits for
// the window's rows and half its columns plus max_disparity more pixels.
#include <algorithm>

#include "models/accel/hls_block_registry.h"
#include "models/accel/pair_stream_block.h"
#include "models/kernels/adsw_matching.h"
#include "stereovp/model/adsw_matching.h"

namespace stereovp {

namespace {

namespace mr = regs::adsw_matching;

class AdswMatchingBlock
    : public PairMatchBlock<model::adsw_matching::Model, kernels::AdswMatchingStream, kernels::AdswMatchingParams,
                            uint16_t, uint32_t, uint32_t> {
public:
    AdswMatchingBlock(const std::string& name, const Model::Params& p)
        : PairMatchBlock(name, p, kernel(p)), synthesised_(p.max_disparity) {
        regs().set(mr::MAX_DISPARITY::offset, unsigned(synthesised_));
        // A centred window: output row y needs input row y + window/2 (window.h).
        set_lag(unsigned(p.window / 2), unsigned(p.window / 2 + p.max_disparity));
        for (uint32_t r : {mr::WEIGHT_LIMIT::offset, mr::SPATIAL_SHIFT::offset, mr::MAX_DISPARITY::offset})
            watch_parameter(r);
    }

private:
    static kernels::AdswMatchingParams kernel(const Model::Params& p) {
        kernels::AdswMatchingParams k;
        k.size = p.window;
        k.max_disparity = p.max_disparity;
        return k;
    }
    void latch_parameters() override {
        const int k = int(regs().get(mr::WEIGHT_LIMIT::offset) & mr::WEIGHT_LIMIT::VALUE::mask);
        const int s = int(regs().get(mr::SPATIAL_SHIFT::offset) & mr::SPATIAL_SHIFT::VALUE::mask);
        const int d = int(regs().get(mr::MAX_DISPARITY::offset) & mr::MAX_DISPARITY::VALUE::mask);
        kernel_params().weight_limit = std::clamp(k, 1, 6);
        kernel_params().spatial_shift = std::min(s, 4);
        kernel_params().max_disparity = std::min(d, synthesised_);
    }

    int synthesised_;
};

}  // namespace

STEREOVP_REGISTER_HLS_BLOCK(adsw_matching, AdswMatchingBlock);

}  // namespace stereovp
