// Speed of the DVS event source model (models/periph/dvs_stereo.*): the
// seed's 250 x 250 random-dot stereogram (12 M events/s read-out) sent on two
// 64-bit streams at 100 MHz of `depth` words into readers that keep up, from
// an enable through the registers. Prints the events, the wall time of
// generating the recording (once, at elaboration) and of simulating it, and
// the events sent per wall second of simulation: what the source adds to a
// VP run of issue 12's 1 M-event benchmark.
// SystemC elaborates once per process, so this is one run, not a Google Benchmark loop.
//
//   dvs_source_bench [SECONDS (0.42: about 1 M events)] [DEPTH (64)]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include <tlm_utils/simple_initiator_socket.h>

#include "models/periph/dvs_stereo.h"
#include "stereovp/regs/dvs_stereo.h"

namespace {

using namespace stereovp;

struct Reader : sc_core::sc_module {
    SC_HAS_PROCESS(Reader);
    AxiStreamChannel& channel;
    std::uint64_t words = 0;
    Reader(sc_core::sc_module_name n, AxiStreamChannel& c) : sc_module(n), channel(c) { SC_THREAD(run); }
    void run() {
        for (bool last = false; !last;) {
            StreamPacket p;
            BeatTimes t;
            channel.read_beats(p, t);
            words += p.data.size() / 8;
            last = p.last;
        }
    }
};

struct Enable : sc_core::sc_module {
    SC_HAS_PROCESS(Enable);
    tlm_utils::simple_initiator_socket<Enable> socket{"socket"};
    explicit Enable(sc_core::sc_module_name n) : sc_module(n) { SC_THREAD(run); }
    void run() {
        std::uint32_t v = regs::dvs_stereo::CTRL::ENABLE::mask;
        tlm::tlm_generic_payload t;
        sc_core::sc_time d = sc_core::SC_ZERO_TIME;
        t.set_command(tlm::TLM_WRITE_COMMAND);
        t.set_address(regs::dvs_stereo::CTRL::offset);
        t.set_data_ptr(reinterpret_cast<unsigned char*>(&v));
        t.set_data_length(4);
        t.set_streaming_width(4);
        socket->b_transport(t, d);
    }
};

double since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int sc_main(int argc, char** argv) {
    const double seconds = argc > 1 ? std::atof(argv[1]) : 0.42;
    const int depth = argc > 2 ? std::atoi(argv[2]) : 64;
    if (seconds <= 0 || seconds > 10 || depth < 1) {
        std::fprintf(stderr, "dvs_source_bench [SECONDS (0..10]] [DEPTH >= 1]\n");
        return 2;
    }
    model::dvs_stereo::Params p;
    p.duration = static_cast<std::uint64_t>(seconds * 1e12);
    auto t0 = std::chrono::steady_clock::now();
    DvsRecording rec = dvs_recording(p, {});
    const double generate_s = since(t0);
    const std::size_t events = rec.recording.events.size();
    DvsStereo dvs("dvs", p, std::move(rec));
    AxiStreamChannel left("left", 64, unsigned(depth), 100000000), right("right", 64, unsigned(depth), 100000000);
    dvs.connect(&left, &right);
    Reader rl("rl", left), rr("rr", right);
    Enable enable("enable");
    enable.socket.bind(dvs.target_socket);
    t0 = std::chrono::steady_clock::now();
    sc_core::sc_start();
    const double simulate_s = since(t0);
    const nlohmann::json r = dvs.report();
    std::printf("dvs_source_bench: %zu events (%llu + %llu words with ticks and END), depth %d: generated in %.3f s, "
                "simulated %.3f ms in %.3f s wall: %.2f M events/s; %llu packets, %llu stalls\n",
                events, static_cast<unsigned long long>(rl.words), static_cast<unsigned long long>(rr.words), depth,
                generate_s, sc_core::sc_time_stamp().to_seconds() * 1e3, simulate_s, double(events) / simulate_s / 1e6,
                static_cast<unsigned long long>(r["left"]["packets"].get<std::uint64_t>() +
                                                r["right"]["packets"].get<std::uint64_t>()),
                static_cast<unsigned long long>(r["stalls"].get<std::uint64_t>()));
    return 0;
}
