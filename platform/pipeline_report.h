// Frame time and fps of the PL's streaming pipeline, accelerator-only and end-to-end.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace stereovp {

/// @brief `pipeline` in report.json (docs/REPORT.md), from the resolved config
/// and the blocks' reports; empty object when the config has no streaming blocks.
///
/// Accelerator-only (analytic, from parameters): a frame streams in W x H x II
/// cycles of the slowest block, plus the fill = the sum of every block's
/// first-pixel latency on the longest source-to-sink chain ((k-1) rows +
/// (k-1)/2 pixels + depth each). `fps` = 1 / (W x H x II / f): frames back to
/// back overlap their fills; `single_frame_fps` = 1 / (frame + fill).
/// Measured: `measured_frame_s` = the sink's last output minus the sources'
/// first input of the last frame (the modelled hardware alone);
/// `end_to_end_frame_s` = from the first block start to the last frame's end
/// divided by frames: DMA, firmware and interrupt handling included.
nlohmann::json pipeline_report(const nlohmann::json& config, const nlohmann::json& components);

/// One human line for the run summary (empty for an empty report).
std::string pipeline_summary(const nlohmann::json& pipeline);

/// One line from report.json's `bus`: each memory target's bandwidth over the
/// run and the busiest port (link) with its wait; empty without traffic.
std::string bus_headline(const nlohmann::json& bus);

}  // namespace stereovp
