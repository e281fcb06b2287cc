#pragma once
// SystemC benches whose checks run inside simulation threads: a test must fail
// when sc_start returns with such a thread unfinished (a deadlock or an event
// that never came), or its checks would silently not have run.
//
//   test::BenchBody body("driver");
//   ... SC_THREAD(run) { body.run([&] { checks... }); }
//   test::run_bench();  // sc_start, then fails for every unfinished body
#include <functional>
#include <string>

#include <systemc>

namespace stereovp::test {

/// @brief Something that must hold when the simulation ends; registered while alive.
class BenchCompletion {
public:
    BenchCompletion(std::string what, std::function<bool()> done);
    virtual ~BenchCompletion();
    BenchCompletion(const BenchCompletion&) = delete;
    BenchCompletion& operator=(const BenchCompletion&) = delete;
    const std::string& what() const { return what_; }
    bool done() const { return done_(); }

private:
    std::string what_;
    std::function<bool()> done_;
};

/// @brief A bench thread's body: done once run() has returned from it.
class BenchBody : public BenchCompletion {
public:
    explicit BenchBody(const std::string& name);
    /// Call from the SC_THREAD; runs `body` and then marks this body finished.
    void run(const std::function<void()>& body);
    bool started() const { return started_; }

private:
    bool started_ = false, finished_ = false;
};

/// sc_start() until nothing is left to do, then a test failure for each
/// registered completion that does not hold (and one if none is registered:
/// the bench forgot to say what it waits for).
void run_bench();
/// The same with sc_start(limit): simulated time ends at the limit.
void run_bench(const sc_core::sc_time& limit);

}  // namespace stereovp::test
