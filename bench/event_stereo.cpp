// Event-camera stereo accuracy and speed (issue 12, docs/FIDELITY.md): the
// seed's dynamic random-dot stereogram and Aloe moved by saccades, each
// through the cooperative spiking network (the accelerator's kernel) and the
// plain event-SAD baseline, PCM at delta 1, 2, 3 side by side; the network's
// host throughput in input events per wall second.
//
//   event_stereo [--scene rds|aloe|both] [--seconds S] [--write DIR]
//
// --write DIR keeps each scene's recording (DIR/<scene>.svpevt, with ground
// truth) and the network's output as a disparity word stream
// (DIR/<scene>_net.bin), the files `stereovp eval --events` scores.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/aloe_data.h"
#include "models/kernels/spiking_stereo.h"
#include "models/kernels/stereo_dvs.h"
#include "tools/event_sad.h"
#include "tools/pcm.h"

namespace {

using namespace stereovp;
namespace aer = kernels::aer;

struct Scene {
  std::string name;
  aer::Recording recording;
  kernels::SpikingStereoParams net;
  eval::EventSadParams sad;
};

// The seed's stimulus: 250 x 250, 100 Hz, flip probability 0.2 (Fig. 14).
Scene rds_scene(double seconds) {
  kernels::RdsParams p;
  p.duration_ps = static_cast<std::int64_t>(seconds * 1e12);
  Scene s{"rds", {}, {}, {}};
  s.recording = {p.width, p.height, true, kernels::rds_events(p)};
  s.net.width = s.sad.width = p.width;
  s.net.height = s.sad.height = p.height;
  s.net.max_disparity = s.sad.max_disparity = 15;
  return s;
}

// Aloe at 160 x 139: its largest disparity, 211 px at 1282 wide, becomes 26 < D = 31.
Scene aloe_scene(double seconds) {
  const int w = 160, h = 139;
  const bench::AloePair pair = bench::load_aloe(w, h);
  kernels::SaccadeParams p;
  p.duration_ps = static_cast<std::int64_t>(seconds * 1e12);
  p.saccade_ps = 3'000'000'000;  // 3 px in 3 ms a side: 1 px/ms
  const kernels::Image8 gt = kernels::resize_ground_truth(bench::to_image(bench::read_grey("aloeGT.png")), w, h);
  Scene s{"aloe", {}, {}, {}};
  s.recording = {w, h, true, kernels::saccade_events(p, bench::to_image(pair.left), bench::to_image(pair.right), gt)};
  s.net.width = s.sad.width = w;
  s.net.height = s.sad.height = h;
  s.net.max_disparity = s.sad.max_disparity = 31;
  // Corresponding pixels of the two views differ in brightness, so a true
  // pair's events are up to ~100 us apart: S = 100 ln 4 = 139 us, and a
  // higher DD threshold over a 5 x 5 window to outvote the many more false
  // coincidences such an S admits (docs/FIDELITY.md, the sweep).
  s.net.tau_c_ps = 100'000'000;
  s.net.dd_threshold = 3072;
  s.net.radius = 2;
  return s;
}

void run(const Scene& s, const std::string& write_dir) {
  const eval::EventGroundTruth gt = eval::EventGroundTruth::from_events(s.recording);
  kernels::SpikingStereoCounters counters;
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<aer::DisparityEvent> net = kernels::run_spiking_stereo(s.net, s.recording.events, &counters);
  const double net_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::vector<aer::DisparityEvent> sad = eval::run_event_sad(s.sad, s.recording.events);
  std::printf("%s: %dx%d, D = %d, %zu input events, S = %.2f us\n", s.name.c_str(), s.recording.width,
              s.recording.height, s.net.max_disparity, s.recording.events.size(), s.net.sensitivity_us());
  std::printf("  network    %s\n", eval::format_pcm(eval::pcm(net, gt)).c_str());
  std::printf("  event SAD  %s\n", eval::format_pcm(eval::pcm(sad, gt)).c_str());
  std::printf("  network: %llu CD spikes, %llu DD spikes, %llu outputs; %.3f s host, %.0f input events/s\n",
              static_cast<unsigned long long>(counters.cd_spikes), static_cast<unsigned long long>(counters.dd_spikes),
              static_cast<unsigned long long>(counters.outputs), net_s, double(s.recording.events.size()) / net_s);
  if (!write_dir.empty()) {
    aer::write_recording(write_dir + "/" + s.name + ".svpevt", s.recording);
    aer::write_file(write_dir + "/" + s.name + "_net.bin", aer::to_bytes(aer::disparity_stream(net)));
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string scene = "both", write_dir;
  double seconds = 1.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "event_stereo: %s: missing value\n", a.c_str());
      return 2;
    }
    const std::string v = argv[++i];
    if (a == "--scene" && (v == "rds" || v == "aloe" || v == "both")) {
      scene = v;
    } else if (a == "--seconds" && std::atof(v.c_str()) > 0) {
      seconds = std::atof(v.c_str());
    } else if (a == "--write") {
      write_dir = v;
    } else {
      std::fprintf(stderr, "event_stereo: bad option %s %s (--scene rds|aloe|both, --seconds S > 0, --write DIR)\n",
                   a.c_str(), v.c_str());
      return 2;
    }
  }
  try {
    if (scene != "aloe") run(rds_scene(seconds), write_dir);
    if (scene != "rds") run(aloe_scene(seconds), write_dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "event_stereo: %s\n", e.what());
    return 2;
  }
  return 0;
}
