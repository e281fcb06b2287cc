#include "tests/support/sc_bench.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace stereovp::test {

namespace {
std::vector<BenchCompletion*>& registry() {
    static std::vector<BenchCompletion*> r;
    return r;
}
}  // namespace

BenchCompletion::BenchCompletion(std::string what, std::function<bool()> done)
    : what_(std::move(what)), done_(std::move(done)) {
    registry().push_back(this);
}

BenchCompletion::~BenchCompletion() {
    auto& r = registry();
    r.erase(std::remove(r.begin(), r.end(), this), r.end());
}

BenchBody::BenchBody(const std::string& name)
    : BenchCompletion("bench body '" + name + "' ran to its end", [this] { return finished_; }) {}

void BenchBody::run(const std::function<void()>& body) {
    started_ = true;
    body();
    finished_ = true;
}

namespace {
void check_completions() {
    for (const BenchCompletion* c : registry())
        EXPECT_TRUE(c->done()) << "when the simulation stopped at " << sc_core::sc_time_stamp()
                               << ", not done: " << c->what();
}
}  // namespace

void run_bench() {
    ASSERT_FALSE(registry().empty()) << "run_bench: no bench body or completion registered";
    sc_core::sc_start();
    check_completions();
}

void run_bench(const sc_core::sc_time& limit) {
    ASSERT_FALSE(registry().empty()) << "run_bench: no bench body or completion registered";
    sc_core::sc_start(limit);
    check_completions();
}

}  // namespace stereovp::test
