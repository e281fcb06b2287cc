// mean_filter: the k x k mean kernel's line stream behind the block's registers and streams.
#include "models/accel/hls_block_registry.h"
#include "models/accel/window_block.h"
#include "models/kernels/mean_filter.h"
#include "stereovp/model/mean_filter.h"

namespace stereovp {

namespace {
using MeanBlock = SizedWindowBlock<model::mean_filter::Model, kernels::MeanFilterStream, kernels::MeanParams, std::uint8_t>;
}  // namespace

STEREOVP_REGISTER_HLS_BLOCK(mean_filter, MeanBlock);

}  // namespace stereovp
