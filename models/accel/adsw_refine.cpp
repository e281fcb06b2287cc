// adsw_refine: both matching maps in, the refined left map out, through the
// refinement kernel's line stream; DELTA, SEG_TOLERANCE and MIN_VOTES are
// latched at ap_start. The inpainting needs the whole voted row, so an output
// row waits one input row more than the centred vote window alone would.
#include <algorithm>

#include "models/accel/hls_block_registry.h"
#include "models/accel/pair_stream_block.h"
#include "models/kernels/adsw_refine.h"
#include "stereovp/model/adsw_refine.h"

namespace stereovp {

namespace {

namespace rr = regs::adsw_refine;

class AdswRefineBlock
    : public MapPairBlock<model::adsw_refine::Model, kernels::AdswRefineStream, kernels::AdswRefineParams> {
public:
    AdswRefineBlock(const std::string& name, const Model::Params& p) : MapPairBlock(name, p, kernel(p)) {
        // Row y is voted once input row y + vote_window/2 is in; its inpainting needs the
        // whole voted row before the first pixel leaves: one row more.
        set_lag(unsigned(p.vote_window / 2 + 1), 0);
        for (uint32_t r : {rr::DELTA::offset, rr::SEG_TOLERANCE::offset, rr::MIN_VOTES::offset}) watch_parameter(r);
    }

private:
    static kernels::AdswRefineParams kernel(const Model::Params& p) {
        kernels::AdswRefineParams k;
        k.size = p.vote_window;
        k.max_disparity = p.max_disparity;
        return k;
    }
    void latch_parameters() override {
        const int delta = int(regs().get(rr::DELTA::offset) & rr::DELTA::VALUE::mask);
        const int votes = int(regs().get(rr::MIN_VOTES::offset) & rr::MIN_VOTES::VALUE::mask);
        kernels::AdswRefineParams& k = kernel_params();
        k.delta = std::max(delta, 1);
        k.seg_tolerance = int(regs().get(rr::SEG_TOLERANCE::offset) & rr::SEG_TOLERANCE::VALUE::mask);
        k.min_votes = std::clamp(votes, 1, k.size * k.size);
    }
};

}  // namespace

STEREOVP_REGISTER_HLS_BLOCK(adsw_refine, AdswRefineBlock);

}  // namespace stereovp
