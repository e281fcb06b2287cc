// adsw_preprocess: the ADSW pre-processing kernel's line stream behind the
// block's registers and streams; MAD_LOW and MAD_HIGH are latched at ap_start.
#include <algorithm>

#include "models/accel/hls_block_registry.h"
#include "models/accel/window_block.h"
#include "models/kernels/adsw_preprocess.h"
#include "stereovp/model/adsw_preprocess.h"

namespace stereovp {

namespace {

namespace ar = regs::adsw_preprocess;

class AdswPreprocessBlock : public WindowBlock<model::adsw_preprocess::Model, kernels::AdswPreprocessStream,
                                               kernels::AdswPreprocessParams, std::uint16_t> {
public:
    AdswPreprocessBlock(const std::string& name, const Model::Params& p)
        : WindowBlock(name, p, kernels::AdswPreprocessParams{}) {
        watch_parameter(ar::MAD_LOW::offset);
        watch_parameter(ar::MAD_HIGH::offset);
    }

private:
    void latch_parameters() override {
        const int low = int(regs().get(ar::MAD_LOW::offset) & ar::MAD_LOW::VALUE::mask);
        const int high = int(regs().get(ar::MAD_HIGH::offset) & ar::MAD_HIGH::VALUE::mask);
        kernel_params().mad_low = low;
        kernel_params().mad_high = std::max(low, high);
    }
};

}  // namespace

STEREOVP_REGISTER_HLS_BLOCK(adsw_preprocess, AdswPreprocessBlock);

}  // namespace stereovp
