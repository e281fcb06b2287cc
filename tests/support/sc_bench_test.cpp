// run_bench fails a test whose bench body never finished, and passes one that did.
#include "tests/support/sc_bench.h"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

namespace stereovp::test {
namespace {

struct Waiter : sc_core::sc_module {
    SC_HAS_PROCESS(Waiter);
    BenchBody body;
    sc_core::sc_event never, soon;
    bool deadlock;
    Waiter(sc_core::sc_module_name n, bool stuck) : sc_module(n), body(stuck ? "stuck" : "fine"), deadlock(stuck) {
        SC_THREAD(run);
    }
    void run() {
        body.run([this] {
            sc_core::wait(sc_core::sc_time(1, sc_core::SC_US));
            if (deadlock) sc_core::wait(never);  // nothing notifies it: the simulation runs out of events
        });
    }
};

TEST(RunBench, FailsWhenABodyIsStuck) {
    Waiter w("w", true);
    EXPECT_NONFATAL_FAILURE(run_bench(), "not done: bench body 'stuck' ran to its end");
    EXPECT_TRUE(w.body.started());
    EXPECT_FALSE(w.body.done());
}

TEST(RunBench, PassesWhenEveryBodyFinished) {
    Waiter w("w", false);
    run_bench();
    EXPECT_TRUE(w.body.done());
    EXPECT_EQ(sc_core::sc_time_stamp(), sc_core::sc_time(1, sc_core::SC_US));
}

}  // namespace
}  // namespace stereovp::test
