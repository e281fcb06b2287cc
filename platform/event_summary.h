// The stderr summary line of each event-driven block (report kind "events",
// e.g. spiking_stereo): the frame pipeline report does not apply to them.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace stereovp {

/// One line per event block that ran: events in, dropped, disparity events
/// out, the measured events per second over its last run beside the analytic
/// bound (clock / mean cycles per event) and where its neuron state lives;
/// empty when none ran.
std::string event_summary(const nlohmann::json& components);

}  // namespace stereovp
