// The census pipeline's HLS blocks as TLM models (one per catalog type).
#pragma once
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "models/accel/stream_block.h"

namespace stereovp {

/// @brief Builds the model of one resolved config component of an HLS block
/// type (mean_filter, census_transform, hamming_correlation, lr_check,
/// median_filter); null for any other type. Each block calls the
/// line-streaming kernel of models/kernels, so its output is bit-exact.
/// Pipeline depth = the catalog's `latency` formula of gen/blocks/<type>.yaml
/// (ported here, see census_blocks.cpp); line buffers from its `resources`.
std::unique_ptr<StreamBlock> make_census_block(const nlohmann::json& component);

/// True for the types make_census_block() knows.
bool is_census_block_type(const std::string& type);

}  // namespace stereovp
