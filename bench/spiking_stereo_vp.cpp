// CPU time of the spiking_stereo block model against the plain kernel on the
// same events (issue 12 item 5: the VP may add at most 30%). The dynamic RDS
// at 250 x 250 (the seed's stimulus) for --seconds of scene, both eyes'
// words fed through 64-bit AXI-Stream FIFOs in DMA-burst packets, the
// disparity events collected from m_axis; the outputs must equal the
// kernel's. Prints events per CPU second of both and the ratio.
//
//   build/bench/spiking_stereo_vp [--seconds 0.45] [--packet WORDS] [--state auto|bram|ddr] [--lanes N]
// (a forced bram ignores the catalog's BRAM budget check: the compute-bound rate)
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <systemc>
#include <tlm_utils/simple_initiator_socket.h>

#include "models/accel/hls_block_registry.h"
#include "models/kernels/spiking_stereo.h"
#include "models/kernels/stereo_dvs.h"
#include "models/stream/axi_stream.h"
#include "stereovp/regs/hls_control.h"

namespace {

using namespace stereovp;
namespace aer = kernels::aer;
namespace hc = regs::hls_control;

// Process CPU time: the machine's other jobs do not count (one thread throughout).
double cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
}

std::vector<uint64_t> eye_words(const std::vector<aer::Event>& events, aer::Eye eye) {
    std::vector<uint64_t> words;
    uint64_t t = 0;
    for (const aer::Event& e : events)
        if (e.eye == eye) words.push_back(aer::event_word(e)), t = e.t_us;
    words.push_back(aer::end_word(t + 1));
    return words;
}

// Feeds the words, starts the block through its register socket (no CPU here) and collects the outputs up to END.
struct Rig : sc_core::sc_module {
    SC_HAS_PROCESS(Rig);
    std::unique_ptr<StreamBlock> block;
    tlm_utils::simple_initiator_socket<Rig> socket{"socket"};
    AxiStreamChannel left{"left", 64, 256, 250000000}, right{"right", 64, 256, 250000000}, out{"out", 64, 256, 250000000};
    std::vector<uint64_t> lw, rw, got;
    std::size_t packet = 256;
    Rig(sc_core::sc_module_name n, const nlohmann::json& cfg) : sc_module(n), block(make_hls_block(cfg)) {
        block->connect("s_axis_left", &left);
        block->connect("s_axis_right", &right);
        block->connect("m_axis", &out);
        socket.bind(block->target_socket);
        SC_THREAD(control);
        SC_THREAD(feed_left);
        SC_THREAD(feed_right);
        SC_THREAD(collect);
    }
    void poke(uint32_t offset, uint32_t v) {
        tlm::tlm_generic_payload t;
        t.set_command(tlm::TLM_WRITE_COMMAND);
        t.set_address(offset);
        t.set_data_ptr(reinterpret_cast<unsigned char*>(&v));
        t.set_data_length(4);
        t.set_streaming_width(4);
        sc_core::sc_time d;
        socket->b_transport(t, d);
    }
    void control() {
        poke(hc::WIDTH::offset, 250);
        poke(hc::HEIGHT::offset, 250);
        poke(hc::CTRL::offset, hc::CTRL::AP_START::mask);
    }
    void feed(AxiStreamChannel& ch, const std::vector<uint64_t>& words) {
        for (std::size_t at = 0; at < words.size(); at += packet) {
            StreamPacket p;
            p.data = aer::to_bytes({words.begin() + long(at), words.begin() + long(std::min(words.size(), at + packet))});
            p.last = at + packet >= words.size();
            ch.write(std::move(p));
        }
    }
    void feed_left() { feed(left, lw); }
    void feed_right() { feed(right, rw); }
    void collect() {
        for (;;) {
            StreamPacket p;
            out.read(p);
            for (uint64_t w : aer::from_bytes(p.data.data(), p.data.size())) got.push_back(w);
            if (p.last) return;
        }
    }
};

}  // namespace

int sc_main(int argc, char** argv) {
    double scene_s = 0.45;
    std::string state = "auto";
    std::size_t packet = 256;
    int lanes = 8;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--seconds")) scene_s = std::atof(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--packet")) packet = std::size_t(std::atol(argv[i + 1]));
        else if (!std::strcmp(argv[i], "--state")) state = argv[i + 1];
        else if (!std::strcmp(argv[i], "--lanes")) lanes = std::atoi(argv[i + 1]);
        else return std::fprintf(stderr, "usage: %s [--seconds S] [--packet WORDS] [--state auto|bram|ddr] [--lanes N]\n", argv[0]), 2;
    }
    kernels::RdsParams rp;
    rp.duration_ps = int64_t(scene_s * 1e12);
    const std::vector<aer::Event> events = kernels::rds_events(rp);
    kernels::SpikingStereoParams p;  // the RDS defaults, 250 x 250, D 15

    double t0 = cpu_seconds();
    const std::vector<aer::DisparityEvent> expected = kernels::run_spiking_stereo(p, events);
    const double kernel_s = cpu_seconds() - t0;

    // The catalog defaults but the state memory and lanes: max 250 x 250, D 15, 100 MHz.
    const nlohmann::json cfg = {{"name", "snn"}, {"type", "spiking_stereo"}, {"state_memory", state}, {"lanes", lanes}};
    Rig rig("rig", cfg);
    rig.packet = packet;
    rig.lw = eye_words(events, aer::Eye::left);
    rig.rw = eye_words(events, aer::Eye::right);
    t0 = cpu_seconds();
    sc_core::sc_start();
    const double vp_s = cpu_seconds() - t0;
    const bool same = aer::disparity_stream(expected).size() == rig.got.size() &&
                      aer::read_disparity_stream(rig.got, "m_axis") == expected;
    const nlohmann::json rep = rig.block->report();
    std::printf("events %zu, outputs %zu (%s the kernel's)\n", events.size(), expected.size(), same ? "equal to" : "DIFFERENT from");
    std::printf("plain kernel: %.3f s, %.2f M events/s\n", kernel_s, double(events.size()) / kernel_s / 1e6);
    std::printf("block model:  %.3f s, %.2f M events/s (%.1f%% more CPU time than the kernel)\n", vp_s,
                double(events.size()) / vp_s / 1e6, (vp_s / kernel_s - 1) * 100);
    std::printf("simulated: %.3f ms, %.2f M events/s measured, bound %.2f M events/s (%.2f cycles/event), state in %s\n",
                (rep.at("last_done_ps").get<double>() - rep.at("last_first_input_ps").get<double>()) * 1e-9,
                rep.at("events_per_s_measured").get<double>() / 1e6, rep.at("events_per_s_bound").get<double>() / 1e6,
                rep.at("cycles_per_event").get<double>(), rep.at("state_memory").at("placement").get<std::string>().c_str());
    return same ? 0 : 1;
}
