#pragma once
#include <functional>
#include <utility>

namespace stereovp {

/// @brief A level-sensitive interrupt wire from a device to a controller.
///
/// Devices drive it with set(); the controller (the GIC, or the CPU for the
/// GIC's output) attaches a sink. A line with no sink is an unconnected wire.
class InterruptLine {
public:
    using Sink = std::function<void(bool level)>;

    void connect(Sink sink) {
        sink_ = std::move(sink);
        if (sink_) sink_(level_);
    }
    void set(bool level) {
        if (level == level_) return;
        level_ = level;
        if (sink_) sink_(level_);
        if (observer_) observer_(level_);
    }
    /// A second listener that only watches (the trace's interrupt tracks).
    void observe(Sink observer) { observer_ = std::move(observer); }
    bool level() const { return level_; }

private:
    Sink sink_;
    Sink observer_;
    bool level_ = false;
};

}  // namespace stereovp
