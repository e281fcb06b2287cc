// crossb_matching: both record streams in, both disparity-word streams out,
// through the cross-based matching kernel's line stream. TAU, TOPHAT_WEIGHT
// and MAX_DISPARITY are latched at ap_start. An output row waits for the
// region's rows below it, and the right-reference map looks max_disparity
// pixels ahead in the left image beyond the arm.
#include <algorithm>

#include "models/accel/hls_block_registry.h"
#include "models/accel/pair_stream_block.h"
#include "models/kernels/crossb_matching.h"
#include "stereovp/model/crossb_matching.h"

namespace stereovp {

namespace {

namespace cm = regs::crossb_matching;

class CrossbMatchingBlock
    : public PairMatchBlock<model::crossb_matching::Model, kernels::CrossbMatchingStream, kernels::CrossbMatchingParams,
                            uint32_t, uint64_t, uint32_t> {
public:
    CrossbMatchingBlock(const std::string& name, const Model::Params& p)
        : PairMatchBlock(name, p, kernel(p)), synthesised_(p.max_disparity) {
        regs().set(cm::MAX_DISPARITY::offset, unsigned(synthesised_));
        // Regions span rows y - L .. y + L: output row y needs input row y + L (window.h).
        set_lag(unsigned(p.max_arm), unsigned(p.max_arm + p.max_disparity));
        for (uint32_t r : {cm::TAU::offset, cm::TOPHAT_WEIGHT::offset, cm::MAX_DISPARITY::offset}) watch_parameter(r);
    }

private:
    static kernels::CrossbMatchingParams kernel(const Model::Params& p) {
        auto k = kernels::CrossbMatchingParams::with_arm(p.max_arm);
        k.max_disparity = p.max_disparity;
        return k;
    }
    void latch_parameters() override {
        const int tau = int(regs().get(cm::TAU::offset) & cm::TAU::VALUE::mask);
        const int d = int(regs().get(cm::MAX_DISPARITY::offset) & cm::MAX_DISPARITY::VALUE::mask);
        kernel_params().tau = std::max(tau, 1);
        kernel_params().tophat_weight = int(regs().get(cm::TOPHAT_WEIGHT::offset) & cm::TOPHAT_WEIGHT::VALUE::mask);
        kernel_params().max_disparity = std::min(d, synthesised_);
    }

    int synthesised_;
};

}  // namespace

STEREOVP_REGISTER_HLS_BLOCK(crossb_matching, CrossbMatchingBlock);

}  // namespace stereovp
