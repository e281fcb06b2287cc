// Files a run writes (--report, --trace, --uart-out, --dump): checked before
// the simulation so a typo costs no run, written with every error reported.
#pragma once
#include <string>
#include <string_view>

namespace stereovp {

/// Throws InputError "<flag> <path>: <why>" unless `path` can be written: an
/// existing file that opens for appending (not a directory), or a new name in
/// a writable directory. Creates nothing.
void check_output_path(const std::string& flag, const std::string& path);

/// Writes `bytes` to `path` (truncating it); throws InputError "<flag> <path>:
/// <why>" when it cannot be opened, written or closed (ENOSPC on a full disk).
void write_output_file(const std::string& flag, const std::string& path, std::string_view bytes);

}  // namespace stereovp
