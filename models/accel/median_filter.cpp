// median_filter: the k x k median kernel's line stream behind the block's registers and streams.
#include "models/accel/hls_block_registry.h"
#include "models/accel/window_block.h"
#include "models/kernels/median_filter.h"
#include "stereovp/model/median_filter.h"

namespace stereovp {

namespace {
using MedianBlock = SizedWindowBlock<model::median_filter::Model, kernels::MedianFilterStream, kernels::MedianParams, std::uint8_t>;
}  // namespace

STEREOVP_REGISTER_HLS_BLOCK(median_filter, MedianBlock);

}  // namespace stereovp
