// `stereovp record-events CONFIG [--set K=V ...] [-c COMPONENT] -o OUT.svpevt`:
// the recording a config's dvs_stereo source sends, written as an event file
// (docs/EVENTS.md) with its ground truth, made by the same code the model
// runs at elaboration (models/periph/dvs_scene.h).
#pragma once
#include <string>
#include <vector>

namespace stereovp {

struct RecordEventsArgs {
    std::string config;
    std::vector<std::string> sets;
    std::string component;  ///< empty: the config's only dvs_stereo
    std::string output;
};

/// Writes the file and prints what it holds to stderr; InputError (exit 2)
/// for a bad config, key, component name or output path.
int record_events(const RecordEventsArgs& a);

}  // namespace stereovp
