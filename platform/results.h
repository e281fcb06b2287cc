// Everything a run leaves behind after the simulation: dumps, trace, report.
#pragma once
#include <string>
#include <vector>

#include "platform/image_io.h"
#include "platform/platform.h"
#include "platform/report.h"
#include "platform/run_result.h"

namespace stereovp {

/// @brief The files one run writes after the simulation (empty name: none).
struct ResultFiles {
    std::string report;
    std::string trace;
    std::vector<DumpSpec> dumps;
    bool summary_report = false;  ///< --report-level summary: no time series
};

/// Writes every dump, the trace and the report, each whatever happened to the
/// others, so one unwritable file loses no other result. Also checks that the
/// UART and stdout output reached their files. The report's shutdown time
/// ends here, after everything but the report itself. Returns one message per output
/// that failed; the report (if it could be written) lists them under
/// `output_errors`.
std::vector<std::string> write_results(Platform& platform, RunResult result, const RunFigures& figures,
                                       const ResultFiles& files);

}  // namespace stereovp
