// census_transform: the n x n census transform kernel's line stream behind the block's registers and streams.
#include "models/accel/hls_block_registry.h"
#include "models/accel/window_block.h"
#include "models/kernels/census.h"
#include "stereovp/model/census_transform.h"

namespace stereovp {

namespace {
using CensusBlock = SizedWindowBlock<model::census_transform::Model, kernels::CensusStream, kernels::CensusParams, std::uint64_t>;
}  // namespace

STEREOVP_REGISTER_HLS_BLOCK(census_transform, CensusBlock);

}  // namespace stereovp
