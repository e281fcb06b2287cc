// The spiking stereo block's cycles per event (models/accel/README.md,
// docs/FIDELITY.md), apart from the SystemC model so that benches compute the
// expected run time from the kernel's EventWork with the same rule.
#pragma once
#include <cstdint>
#include <string>

#include "models/kernels/spiking_stereo.h"

namespace stereovp {

/// @brief What sets an event's time: the lanes, and where the neuron state lives.
struct SpikingStereoTiming {
    unsigned lanes = 8;
    bool state_in_ddr = false;
    unsigned state_port_bytes = 16;  ///< the DDR port's bytes per block cycle
    unsigned neuron_bytes = 7;       ///< one neuron's state word in DDR (potential, time, flags)

    /// Issue cycles of one event: its CD fan-out, the C+/C- inputs of its CD
    /// spikes and the inhibitions of its DD spikes, each `lanes` neurons a
    /// cycle (a dropped event or one reaching no CD still takes its cycle).
    /// With the state in DDR, at least the cycles its state bytes take on the
    /// port: every update reads and writes its neuron, and a DD spike reads the
    /// two CDs of its place for the output.
    uint64_t cycles(const kernels::EventWork& w) const {
        const uint64_t compute = ceil_div(w.cd_updates, lanes) + ceil_div(w.dd_updates, lanes) +
                                 ceil_div(w.dd_inhibited, lanes);
        uint64_t c = compute > 0 ? compute : 1;
        if (state_in_ddr) {
            const uint64_t updates = uint64_t(w.cd_updates) + w.dd_updates + w.dd_inhibited;
            const uint64_t bytes = (2 * updates + 2 * uint64_t(w.dd_spikes)) * neuron_bytes;
            c = c > ceil_div(bytes, state_port_bytes) ? c : ceil_div(bytes, state_port_bytes);
        }
        return c;
    }
    /// The fewest cycles an event inside the sensor takes: D + 1 CD updates, no spike.
    uint64_t min_cycles(int max_disparity) const {
        kernels::EventWork w;
        w.cd_updates = uint32_t(max_disparity + 1);
        return cycles(w);
    }

private:
    static uint64_t ceil_div(uint64_t a, uint64_t b) { return (a + b - 1) / b; }
};

}  // namespace stereovp
