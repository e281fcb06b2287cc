// Subcommands written in Python (`stereovp sweep`, `stereovp plot`): the
// binary hands its process over to the module beside the validator.
#pragma once
#include <string>
#include <vector>

namespace stereovp {

/// Replaces this process by `STEREOVP_PYTHON -m MODULE ARGS...` with
/// PYTHONPATH = python_package_dir() (then <prefix>/pyevents, the PyPI reader of
/// `import-events`, where run.sh installed it) and STEREOVP_BIN = this
/// executable, so the tool runs points with the same binary. Returns only if exec fails (throws
/// SetupError then).
[[noreturn]] void exec_python_tool(const std::string& module, const std::vector<std::string>& args);

}  // namespace stereovp
