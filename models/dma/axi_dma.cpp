#include "models/dma/axi_dma.h"

#include "models/bus/interconnect.h"
#include "models/common/trace_recorder.h"
#include "models/common/register_access.h"
#include "stereovp/regs/axi_dma.h"

namespace stereovp {

namespace dma = regs::axi_dma;
// Both channels share one bit layout (the catalog aliases it); MM2S names are used for both.
namespace cr_bits = dma::MM2S_DMACR;
namespace sr_bits = dma::MM2S_DMASR;

AxiDma::AxiDma(sc_core::sc_module_name name, const model::axi_dma::Params& params, BusMaster& mm2s_bus, BusMaster& s2mm_bus)
    : sc_module(name),
      target_socket("target_socket"),
      initiator_socket("initiator_socket"),
      params_(params),
      regs_(this->name(), dma::registers, dma::reserved),
      mm2s_{"mm2s", false, dma::MM2S_DMACR::offset, dma::MM2S_DMASR::offset, dma::MM2S_SA::offset,
            dma::MM2S_SA_MSB::offset, dma::MM2S_LENGTH::offset, &mm2s_bus, &mm2s_irq},
      s2mm_{"s2mm", true, dma::S2MM_DMACR::offset, dma::S2MM_DMASR::offset, dma::S2MM_DA::offset,
            dma::S2MM_DA_MSB::offset, dma::S2MM_LENGTH::offset, &s2mm_bus, &s2mm_irq} {
    target_socket.register_b_transport(this, &AxiDma::b_transport);
    target_socket.register_transport_dbg(this, &AxiDma::transport_dbg);
    attach_channel_hooks(mm2s_);
    attach_channel_hooks(s2mm_);
    for (Channel* ch : {&mm2s_, &s2mm_}) {
        ch->bus->on_complete([ch](uint64_t tag) { ch->done_tags.push_back(tag); });
    }
    SC_THREAD(mm2s_thread);
    SC_THREAD(s2mm_thread);
}

void AxiDma::set_trace(TraceRecorder* trace) {
    trace_ = trace;
    if (!trace_) return;
    const unsigned pid = trace_->process(name());
    mm2s_.track = trace_->track(pid, "MM2S transfers");
    s2mm_.track = trace_->track(pid, "S2MM transfers");
}

void AxiDma::attach_channel_hooks(Channel& ch) {
    regs_.on_write(ch.cr, [this, &ch](uint32_t, uint32_t old, uint32_t) { on_control_write(ch, old); });
    regs_.on_write(ch.sr, [this, &ch](uint32_t, uint32_t, uint32_t) { update_irq(ch); });
    regs_.on_write(ch.length, [this, &ch](uint32_t, uint32_t, uint32_t) { on_length_write(ch); });
}

void AxiDma::b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay) {
    access_delay_ = delay;
    serve_register_access(regs_, trans);
}

unsigned AxiDma::transport_dbg(tlm::tlm_generic_payload& trans) { return serve_register_debug(regs_, trans); }

bool AxiDma::running(const Channel& ch) const { return (regs_.get(ch.cr) & cr_bits::RS::mask) != 0; }

void AxiDma::on_control_write(Channel& ch, uint32_t old) {
    if (regs_.get(ch.cr) & cr_bits::RESET::mask) {
        // Either channel's Reset resets the whole engine; the bit reads 0 once done (at once here).
        reset_engine();
        return;
    }
    const bool was_running = old & cr_bits::RS::mask;
    if (running(ch) && !was_running) regs_.clear_bits(ch.sr, sr_bits::HALTED::mask);
    if (!running(ch) && was_running) halt_when_idle(ch);
    update_irq(ch);
}

// Stopping mid-transfer takes effect at the next burst (MM2S) or packet (S2MM) boundary;
// the transfer thread sets Halted then.
void AxiDma::halt_when_idle(Channel& ch) {
    if (ch.busy) {
        ch.abort.notify(sc_core::SC_ZERO_TIME);  // an S2MM waiting for a packet stops waiting
        return;
    }
    regs_.set_bits(ch.sr, sr_bits::HALTED::mask);
    regs_.clear_bits(ch.sr, sr_bits::IDLE::mask);
}

void AxiDma::on_length_write(Channel& ch) {
    // The register implements length_width bits; a wider value keeps its low bits.
    const uint32_t length = regs_.get(ch.length) & static_cast<uint32_t>((uint64_t{1} << params_.length_width) - 1);
    regs_.set(ch.length, length);
    // PG021: LENGTH is written after RS; a write to a halted or busy channel is not a start,
    // nor is a length of 0 (DMAIntErr is fixed at 0 in direct register mode).
    if (!running(ch) || ch.busy || (regs_.get(ch.sr) & sr_bits::HALTED::mask) || length == 0) return;
    ch.started = sc_core::sc_time_stamp() + access_delay_;
    regs_.clear_bits(ch.sr, sr_bits::IDLE::mask);
    ch.address_at_start = channel_address(ch);
    ch.length_at_start = length;
    ch.busy = true;
    ch.start_pending = true;
    ch.start_at = ch.started;
    ch.start.notify(access_delay_);
}

void AxiDma::reset_engine() {
    for (Channel* ch : {&mm2s_, &s2mm_}) {
        ++ch->generation;
        ch->busy = false;
        ch->start_pending = false;
        ch->in_flight.clear();
        ch->abort.notify(sc_core::SC_ZERO_TIME);
    }
    regs_.reset();
    update_irq(mm2s_);
    update_irq(s2mm_);
}

void AxiDma::update_irq(Channel& ch) {
    const uint32_t sr = regs_.get(ch.sr);
    const uint32_t cr = regs_.get(ch.cr);
    const bool ioc = (sr & sr_bits::IOC_IRQ::mask) && (cr & cr_bits::IOC_IRQEN::mask);
    const bool err = (sr & sr_bits::ERR_IRQ::mask) && (cr & cr_bits::ERR_IRQEN::mask);
    ch.irq->set(ioc || err);
}

void AxiDma::finish(Channel& ch, uint32_t error_bit) {
    ch.busy = false;
    if (error_bit) {
        ++ch.errors;
        regs_.clear_bits(ch.cr, cr_bits::RS::mask);
        regs_.clear_bits(ch.sr, sr_bits::IDLE::mask);
        regs_.set_bits(ch.sr, error_bit | sr_bits::HALTED::mask | sr_bits::ERR_IRQ::mask);
        // An error halts the whole engine: the other channel's RS clears too (it reports no error).
        Channel& other = &ch == &mm2s_ ? s2mm_ : mm2s_;
        if (running(other)) {
            regs_.clear_bits(other.cr, cr_bits::RS::mask);
            halt_when_idle(other);
            update_irq(other);
        }
    } else if (!running(ch)) {
        regs_.set_bits(ch.sr, sr_bits::HALTED::mask);  // stopped by RS=0 before the end
    } else {
        ++ch.transfers;
        regs_.set_bits(ch.sr, sr_bits::IDLE::mask | sr_bits::IOC_IRQ::mask);
    }
    if (trace_)
        trace_->span(ch.track, "dma", error_bit ? "error" : "transfer", ch.started, sc_core::sc_time_stamp() - ch.started,
                     {{"address", channel_address(ch)}, {"bytes", ch.transfer_bytes}});
    update_irq(ch);
}

std::vector<std::string> AxiDma::activity() const {
    std::vector<std::string> out;
    for (const Channel* ch : {&mm2s_, &s2mm_}) {
        if (!ch->on_stream) continue;
        const std::string stream = ch->stream ? ch->stream->name() : std::string("(unconnected)");
        const std::string done = std::to_string(ch->transfer_bytes) + " of " + std::to_string(regs_.get(ch->length)) +
                                 " bytes " + (ch->s2mm ? "received" : "read");
        out.push_back(std::string(ch->label) + (ch->s2mm ? ": waiting for data on stream " : ": blocked writing stream ") +
                      stream + " (" + done + ")");
    }
    return out;
}

nlohmann::json AxiDma::report() const {
    nlohmann::json out = nlohmann::json::object();
    for (const Channel* ch : {&mm2s_, &s2mm_})
        out[ch->label] = {{"transfers", ch->transfers}, {"bytes", ch->bytes}, {"errors", ch->errors}};
    return out;
}

}  // namespace stereovp
