// run_process: output of both pipes, exit status, signals, environment, and no
// deadlock when the child fills the pipe we would otherwise read second.
#include "platform/process.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace stereovp {
namespace {

TEST(RunProcess, ReadsBothPipesWithoutDeadlock) {
    // 1 MiB to stderr first, then to stdout: far beyond a 64 KiB pipe buffer.
    const auto r = run_process("/bin/sh", {"-c", "head -c 1048576 /dev/zero >&2; head -c 1048576 /dev/zero; exit 3"});
    EXPECT_FALSE(r.signalled);
    EXPECT_EQ(r.exit_status, 3);
    EXPECT_EQ(r.out.size(), 1048576u);
    EXPECT_EQ(r.err.size(), 1048576u);
}

TEST(RunProcess, ArgumentsAreNotInterpretedByAShell) {
    const auto r = run_process("/bin/echo", {"a b", "$HOME", "'q'"});
    EXPECT_EQ(r.out, "a b $HOME 'q'\n");
}

TEST(RunProcess, EnvironmentOverrideReplacesTheVariable) {
    setenv("STEREOVP_TEST_VAR", "old", 1);
    const auto r = run_process("/bin/sh", {"-c", "echo \"$STEREOVP_TEST_VAR\"; env | grep -c ^STEREOVP_TEST_VAR="},
                               {"STEREOVP_TEST_VAR=new"});
    EXPECT_EQ(r.out, "new\n1\n");
}

TEST(RunProcess, SignalAndMissingProgram) {
    const auto r = run_process("/bin/sh", {"-c", "kill -TERM $$"});
    EXPECT_TRUE(r.signalled);
    EXPECT_EQ(r.signal, 15);
    EXPECT_THROW(run_process("/nonexistent/program", {}), std::runtime_error);
}

}  // namespace
}  // namespace stereovp
