#include "platform/platform.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "platform/config.h"
#include "platform/image_io.h"
#include "platform/trace_options.h"

namespace stereovp {

namespace {

CpuParams cpu_params(const nlohmann::json& cpu) {
    CpuParams p;
    p.frequency_hz = cpu.at("frequency").get<uint64_t>();
    p.cpi = cpu.at("cpi").get<double>();
    p.quantum = config_time(cpu.at("quantum"));
    p.timer_frequency_hz = cpu.at("timer_frequency").get<uint64_t>();
    p.start_el = cpu.at("start_el").get<unsigned>();
    return p;
}
}  // namespace

Platform::Platform(const nlohmann::json& config, const ModelRegistry& registry, ElfImage firmware,
                   const PlatformOptions& options)
    : config_(config) {
    build(registry, options);
    const auto& cpu_cfg = config_.at("cpu");
    cpu_ = std::make_unique<ArmCpu>("cpu", cpu_params(cpu_cfg), address_map(), std::move(firmware));
    cpu_->initiator_socket.bind(router_->add_master("cpu"));
    cpu_->set_command_line(options.firmware_argv);
    context_->cpu_irq.connect([this](bool level) { cpu_->set_irq(level); });
    context_->cpu_fiq.connect([this](bool level) { cpu_->set_fiq(level); });
    InterruptLine& timer_line = context_->interrupt(cpu_cfg.at("timer_irq").get<unsigned>());
    cpu_->timer.physical_irq.connect([&timer_line](bool level) { timer_line.set(level); });
    register_map_ = std::make_unique<RegisterMap>(config_);
    cpu_->set_register_map(register_map_.get());
    build_tracers(options);
    build_debugger(options);
    if (trace_) {
        cpu_->set_trace(trace_.get());
        trace_interrupts();
    }
}

Platform::Platform(const nlohmann::json& config, const ModelRegistry& registry, const PlatformOptions& options,
                   tlm::tlm_initiator_socket<32>& bus_master)
    : config_(config) {
    build(registry, options);
    bus_master.bind(router_->add_master("cpu"));
}

void Platform::build_debugger(const PlatformOptions& options) {
    if (!options.gdb_port) return;
    try {
        gdb_ = std::make_unique<GdbServer>(*options.gdb_port);
    } catch (const std::runtime_error& e) {
        throw InputError(e.what());
    }
    // The port line is what scripts wait for (--gdb 0 picks a free port).
    std::fprintf(stderr, "stereovp: GDB server on 127.0.0.1:%u (target remote :%u)%s\n", gdb_->port(), gdb_->port(),
                 options.gdb_wait ? ", waiting for GDB at the entry point" : "");
    std::fflush(stderr);
    cpu_->attach_debugger(gdb_.get(), options.gdb_wait);
}

void Platform::build_tracers(const PlatformOptions& options) {
    // A trace file that cannot be created is bad input, like any other flag.
    auto create = [](auto make) {
        try {
            return make();
        } catch (const InputError&) {
            throw;
        } catch (const std::runtime_error& e) {
            throw InputError(e.what());
        }
    };
    if (!options.trace_mmio.empty()) {
        mmio_tracer_ = create([&] { return std::make_unique<MmioTracer>(options.trace_mmio, config_); });
        router_->set_observer([this](const std::string& master, const tlm::tlm_generic_payload& t, const sc_core::sc_time& start) {
            uint64_t value = 0;
            std::memcpy(&value, t.get_data_ptr(), std::min<unsigned>(t.get_data_length(), sizeof value));
            mmio_tracer_->record(start.value(), master, t.get_address(), t.get_data_length(), value, t.is_write(),
                                 t.is_response_ok());
        });
    }
    if (!options.trace_insn.empty()) {
        const TraceWindow window = parse_trace_window(options.trace_insn_start, options.trace_insn_stop, cpu_->symbols());
        insn_tracer_ = create([&] { return std::make_unique<InsnTracer>(options.trace_insn, cpu_->symbols(), window); });
        cpu_->set_insn_tracer(insn_tracer_.get());
    }
}

Platform::~Platform() = default;

void Platform::build(const ModelRegistry& registry, const PlatformOptions& options) {
    console_ = options.uart_out.empty() ? std::make_unique<Console>() : std::make_unique<Console>(options.uart_out);
    router_ = std::make_unique<Router>("bus");
    context_ = std::make_unique<BuildContext>(config_, *router_, *console_,
                                              config_time(config_.at("interconnect").at("mmio_latency")));
    context_->warn = [this](const std::string& message) {
        std::fprintf(stderr, "stereovp: warning: %s\n", message.c_str());
        warnings_.push_back(message);
    };
    context_->timing_only = options.timing_only;
    context_->load_frame = [](const std::string& file, unsigned width, unsigned height) {
        try {
            return read_frame_file(file, int(width), int(height), file).pixels;
        } catch (const InputError& e) {
            throw ConfigEntryError("frames", e.what());
        }
    };
    context_->decode_image = decode_grey;
    if (!options.trace.empty()) {
        try {
            trace_ = std::make_unique<TraceRecorder>(options.trace);
        } catch (const std::runtime_error& e) {
            throw InputError(std::string("--trace ") + e.what());
        }
    }
    build_interconnect();
    build_streams();
    build_components(registry);
}

void Platform::build_components(const ModelRegistry& registry) {
    for (const auto& cfg : config_.at("components")) {
        const std::string name = cfg.at("name");
        const std::string type = cfg.at("type");
        const std::string where = cfg.value("_loc", std::string("config")) + ": error: components." + name;
        // `implementation: rtl` picks the Verilated models' factory (models/rtl), which
        // this build has only if Verilator was found when it was configured.
        const bool rtl = cfg.value("implementation", std::string("tlm")) == "rtl";
        const ModelRegistry::Factory* factory = registry.find(rtl ? std::string(kRtlModelType) : type);
        if (!factory && rtl)
            throw InputError(where + ".implementation: rtl, but this build has no RTL models (Verilator was not "
                             "found when it was configured; install the verilator package and reconfigure)");
        // The validator knows every catalog type; a type without a model yet
        // is still a real limit of this build, so say so instead of skipping it.
        if (!factory)
            throw InputError(where + ".type: block type '" + type + "' has no simulation model in this build");
        std::unique_ptr<Component> component;
        try {
            component = (*factory)(cfg, *context_);
        } catch (const ConfigEntryError& e) {
            throw InputError(where + "." + e.key() + ": " + e.what());
        }
        for (const auto& region : cfg.at("regions")) {
            const std::string region_name = region.at("name");
            tlm::tlm_target_socket<32>* socket = component->target(region_name);
            if (!socket) throw std::logic_error(name + ": model has no socket for region " + region_name);
            const bool registers = region.at("registers").get<bool>();
            router_->add_target(name + "." + region_name, region.at("base").get<uint64_t>(),
                                region.at("size").get<uint64_t>(),
                                registers ? context_->mmio_latency : sc_core::SC_ZERO_TIME)
                .bind(*socket);
        }
        components_.emplace_back(name, std::move(component));
    }
}

void Platform::build_interconnect() {
    const auto& cfg = config_.at("interconnect");
    interconnect_ = std::make_unique<Interconnect>(*router_, config_time(cfg.at("stats_window")));
    interconnect_->set_trace(trace_.get());
    for (const auto& [name, port] : cfg.at("ports").items()) {
        if (name == "_loc") continue;
        interconnect_->add_port(name, {port.at("data_width").get<unsigned>(), port.at("clock").get<uint64_t>(),
                                       port.at("address_cycles").get<unsigned>(), port.at("priority").get<unsigned>()});
    }
    context_->interconnect = interconnect_.get();
}

void Platform::build_streams() {
    for (const auto& s : config_.at("streams")) {
        const std::string from = s.at("from"), to = s.at("to");
        // depth 0 is a wire in the RTL; the wire still hands over one beat at a time.
        const unsigned depth = std::max(1u, s.at("depth").get<unsigned>());
        streams_.emplace_back(from + "->" + to, s.at("width").get<unsigned>(), depth, s.at("clock").get<uint64_t>());
        streams_.back().set_trace(trace_.get());
        context_->stream_ends[from] = &streams_.back();
        context_->stream_ends[to] = &streams_.back();
    }
}

namespace {
std::string hex(uint64_t v) {
    char b[24];
    std::snprintf(b, sizeof b, "0x%llx", static_cast<unsigned long long>(v));
    return b;
}
}  // namespace

void Platform::debug_access(uint64_t address, uint8_t* data, uint64_t length, bool write) {
    const std::string where = hex(address) + ".." + hex(address + length);
    const Router::Region* region = router_->decode(address);
    if (!region) throw InputError(where + " is not in any memory region of the config");
    const std::string component = region->name.substr(0, region->name.find('.'));
    bool memory = false;
    for (const auto& cfg : config_.at("components"))
        if (cfg.at("name") == component) memory = cfg.value("kind", "") == "memory";
    if (!memory) throw InputError(where + " is in " + region->name + ", which is not a memory");
    if (length > region->size - (address - region->base))
        throw InputError(where + " overflows " + region->name + ", which ends at " + hex(region->base + region->size));
    for (auto& [name, c] : components_) {
        if (name != component) continue;
        tlm::tlm_generic_payload trans;
        trans.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
        trans.set_address(address - region->base);
        trans.set_data_ptr(data);
        trans.set_data_length(static_cast<unsigned>(length));
        trans.set_streaming_width(static_cast<unsigned>(length));
        // The socket's own interface: callable before elaboration has bound the ports.
        auto* socket = c->target(region->name.substr(component.size() + 1));
        const unsigned moved = socket->get_base_interface().transport_dbg(trans);
        if (moved != length)
            throw std::runtime_error(region->name + ": debug transport moved " + std::to_string(moved) + " bytes");
    }
}

nlohmann::json Platform::bus_report() const { return interconnect_->report(); }

nlohmann::json Platform::stream_reports() const {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& s : streams_) out[s.name()] = s.report();
    return out;
}

std::string Platform::bus_summary() const { return interconnect_->summary(); }

void Platform::finish_trace() {
    if (!trace_) return;
    if (cpu_) cpu_->finish_trace();
    interconnect_->finish_trace();
    trace_->close();
}

std::vector<std::string> Platform::finish_debug_traces() {
    std::vector<std::string> failed;
    auto close = [&](const char* flag, auto& tracer) {
        if (!tracer) return;
        try {
            tracer->close();
        } catch (const std::runtime_error& e) {
            failed.push_back(std::string(flag) + " " + e.what());
        }
    };
    close("--trace-mmio", mmio_tracer_);
    close("--trace-insn", insn_tracer_);
    return failed;
}

void Platform::trace_interrupts() {
    // One track per interrupt a component drives, and the GIC's nIRQ into the core.
    const unsigned pid = trace_->process("IRQ");
    auto watch = [this, pid](InterruptLine& line, const std::string& name) {
        const unsigned track = trace_->track(pid, name);
        auto since = std::make_shared<sc_core::sc_time>();
        line.observe([this, track, since](bool level) {
            if (level) *since = sc_core::sc_time_stamp();
            else trace_->span(track, "irq", "asserted", *since, sc_core::sc_time_stamp() - *since);
        });
    };
    for (const auto& c : config_.at("components"))
        for (const auto& [line, id] : c.at("irqs").items())
            if (line != "_loc")
                watch(context_->interrupt(id.get<unsigned>()),
                      std::to_string(id.get<unsigned>()) + " " + c.at("name").get<std::string>() + "." + line);
    watch(context_->cpu_irq, "nIRQ to the core");
}

std::vector<AddressWindow> Platform::address_map() const {
    std::vector<AddressWindow> map;
    for (const auto& r : router_->regions()) map.push_back({r.name, r.base, r.size});
    return map;
}

std::vector<std::string> Platform::blocked() const {
    std::vector<std::string> out;
    for (const auto& [name, c] : components_)
        for (const auto& what : c->activity()) out.push_back(name + ": " + what);
    return out;
}

nlohmann::json Platform::component_reports() const {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [name, c] : components_) {
        nlohmann::json section = nlohmann::json::object();
        c->report(section);
        if (!section.empty()) out[name] = section;
    }
    return out;
}

}  // namespace stereovp
