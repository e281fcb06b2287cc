// crossb_preprocess: the cross-based design's pre-processing kernel (tophat
// and mini-census records) behind the block's streams; no run-time registers.
#include "models/accel/hls_block_registry.h"
#include "models/accel/window_block.h"
#include "models/kernels/crossb_preprocess.h"
#include "stereovp/model/crossb_preprocess.h"

namespace stereovp {

namespace {

class CrossbPreprocessBlock : public WindowBlock<model::crossb_preprocess::Model, kernels::CrossbPreprocessStream,
                                                 kernels::CrossbPreprocessParams, std::uint32_t> {
public:
    CrossbPreprocessBlock(const std::string& name, const Model::Params& p)
        : WindowBlock(name, p, kernels::CrossbPreprocessParams::with_radius(p.tophat_radius)) {}
};

}  // namespace

STEREOVP_REGISTER_HLS_BLOCK(crossb_preprocess, CrossbPreprocessBlock);

}  // namespace stereovp
