#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "platform/platform.h"
#include "platform/run_result.h"

namespace stereovp {

/// The run's report (keys documented in the README, "report.json").
nlohmann::json make_report(Platform& platform, const RunResult& result);

/// Writes `report` as indented JSON; throws InputError ("--report PATH: why") if the file cannot be written.
void write_json(const nlohmann::json& report, const std::string& path);

}  // namespace stereovp
