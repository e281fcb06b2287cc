// The analytic side of the pipeline report: each stage's time per frame at
// its width x clock, from the run's byte counts and the config.
#pragma once
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "platform/pipeline_report.h"

namespace stereovp {

/// @brief One stage data passes through, and how long a frame keeps it busy.
struct PipelineStage {
    std::string name;  ///< block instance, stream FROM->TO, DMA channel, port link or memory
    std::string kind;  ///< block, stream, dma, camera, port, memory
    double frame_s;    ///< time per frame at the stage's width x clock
};

/// Every stage that moved data in the run: blocks W x H x II / f; streams
/// beats / clock; DMA channels' memory-map side beats / clock; port links
/// (beats + address cycles per burst) / clock; memories bytes / bandwidth;
/// cameras their frame period.
/// Byte counts are per frame: the run's totals over `frames`.
std::vector<PipelineStage> pipeline_stages(const PipelineInputs& in, const std::set<std::string>& blocks, uint64_t frames);

}  // namespace stereovp
