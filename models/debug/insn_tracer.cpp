#include "models/debug/insn_tracer.h"

#include <capstone/capstone.h>

#include <cinttypes>
#include <stdexcept>

namespace stereovp {

InsnTracer::InsnTracer(const std::string& path, const Symbolizer* symbols, TraceWindow window)
    : out_(path), symbols_(symbols), window_(window),
      state_(window.start_pc || window.start_ps ? State::waiting : State::tracing) {
    csh handle;
    if (cs_open(CS_ARCH_ARM64, CS_MODE_ARM, &handle) != CS_ERR_OK)
        throw std::runtime_error("capstone: cannot open an AArch64 disassembler");
    capstone_ = handle;
    std::fprintf(out_.get(), "# time_us pc encoding instruction\n");
}

InsnTracer::~InsnTracer() {
    csh handle = capstone_;
    cs_close(&handle);
}

const std::string& InsnTracer::disassemble(uint64_t pc, uint32_t encoding) {
    auto it = text_.find(pc);
    if (it != text_.end()) return it->second;
    cs_insn* insn = nullptr;
    const uint8_t* bytes = reinterpret_cast<const uint8_t*>(&encoding);
    std::string text = "(undefined)";
    if (cs_disasm(capstone_, bytes, 4, pc, 1, &insn) == 1) {
        text = std::string(insn->mnemonic) + (insn->op_str[0] ? " " : "") + insn->op_str;
        cs_free(insn, 1);
    }
    return text_.emplace(pc, std::move(text)).first->second;
}

void InsnTracer::record(uint64_t time_ps, uint64_t pc, uint32_t encoding) {
    if (state_ == State::done) return;
    if (state_ == State::waiting) {
        // With both a start PC and a start time, whichever comes first opens the window.
        const bool at_pc = window_.start_pc && pc == *window_.start_pc;
        const bool at_time = window_.start_ps && time_ps >= *window_.start_ps;
        if (!at_pc && !at_time) return;
        state_ = State::tracing;
    }
    if (window_.stop_ps && time_ps > *window_.stop_ps) {
        state_ = State::done;
        std::fflush(out_.get());
        return;
    }
    if (symbols_) {
        const Symbolizer::Location loc = symbols_->lookup(pc);
        if (loc.function != function_) {
            function_ = loc.function;
            std::fprintf(out_.get(), "%s:\n", function_.empty() ? "?" : function_.c_str());
        }
    }
    std::fprintf(out_.get(), "%s %016" PRIx64 " %08" PRIx32 " %s\n", format_us(time_ps).c_str(), pc, encoding,
                 disassemble(pc, encoding).c_str());
    ++recorded_;
    if (window_.stop_pc && pc == *window_.stop_pc) {
        state_ = State::done;
        std::fflush(out_.get());
    }
}

}  // namespace stereovp
