// Frame rate of the PL's streaming pipeline: what the system delivered
// (measured), the analytic bound beside it, and the stage that limits it.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace stereovp {

/// @brief What the pipeline report is computed from: the resolved config and
/// the run's component, stream and bus reports (report.json's sections).
struct PipelineInputs {
    const nlohmann::json& config;
    const nlohmann::json& components;
    const nlohmann::json& streams;
    const nlohmann::json& bus;
};

/// @brief `pipeline` in report.json (docs/REPORT.md); an empty object when
/// the config has no streaming blocks between a source and a sink.
///
/// Measured: frame i runs from the first ap_start of any block to the last
/// ap_done of the sinks. The headline `measured.fps` is the steady state: the
/// frames after the first, from the start of one to the start of the next
/// (the last one to its end). One frame only gives that frame's time
/// (`steady_state` false); no completed frame gives no rate at all.
/// Analytic: every stage's time per frame at its width x clock (block
/// W x H x II / f, stream beats / clock, DMA and port beats / clock, DDR bytes /
/// bandwidth); the slowest bounds the rate, plus the pipeline fill when the
/// frames do not overlap. `stages` lists each with its utilisation (time per
/// frame / measured frame time); `critical_stage` is the busiest, and
/// `bottleneck` names what holds the rate when it is more than 1% below the bound.
nlohmann::json pipeline_report(const PipelineInputs& in);

/// The summary lines for stderr (empty for an empty report): the measured
/// rate, the bound and the critical stage or bottleneck.
std::string pipeline_summary(const nlohmann::json& pipeline);

/// One line from report.json's `bus`: each memory target's bandwidth over the
/// run and the busiest port (link) with its wait; empty without traffic.
std::string bus_headline(const nlohmann::json& bus);

}  // namespace stereovp
