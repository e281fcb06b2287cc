// Running a helper program without a shell: posix_spawn with pipes.
#pragma once
#include <string>
#include <vector>

namespace stereovp {

/// @brief What a finished child process left behind.
struct ProcessResult {
    int exit_status = 0;  ///< valid when !signalled
    bool signalled = false;
    int signal = 0;
    std::string out, err;
};

/// Runs `program` (a path, not looked up in PATH) with argv = {program, args...}
/// in the current directory, the environment plus `env` ("NAME=value", replacing
/// a variable of that name), stdin from /dev/null. stdout and stderr are read
/// together (poll) so neither pipe can fill up and block the child.
/// Throws std::runtime_error if the program cannot be started.
ProcessResult run_process(const std::string& program, const std::vector<std::string>& args,
                          const std::vector<std::string>& env = {});

}  // namespace stereovp
