// Output files (--report, --trace, --uart-out, --dump) are checked before the
// run, so a typo in a path costs no simulation.
#pragma once
#include <string>

namespace stereovp {

/// InputError "<option> <path>: cannot open the file for writing" unless the
/// file can be written; a file created by the probe is removed again.
void check_output_file(const std::string& path, const std::string& option);

}  // namespace stereovp
