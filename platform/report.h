#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "platform/platform.h"
#include "platform/run_result.h"

namespace stereovp {

/// What the run measured, gathered once after the simulation: the summary on
/// stderr and the report both read it.
struct RunFigures {
    nlohmann::json components, streams, bus, pipeline;
};
RunFigures run_figures(Platform& platform);

/// The run's report (keys documented in the README, "report.json").
nlohmann::json make_report(Platform& platform, const RunResult& result, const RunFigures& figures);

/// `--report-level summary`: drops the time series (bandwidth per window,
/// latency histograms, per-frame logs) and keeps every total and figure.
void strip_series(nlohmann::json& report);

/// The resource estimate of the whole PL: the sum over every component report
/// with a `resources` entry (the HLS blocks) of bram18k, lut, ff and dsp,
/// and the components summed; a block without a formula for a kind is listed
/// under `missing.<kind>`.
nlohmann::json resources_total(const nlohmann::json& component_reports);

/// Writes `report` as indented JSON; throws InputError ("--report PATH: why") if the file cannot be written.
void write_json(const nlohmann::json& report, const std::string& path);

}  // namespace stereovp
