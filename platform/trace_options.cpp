#include "platform/trace_options.h"

#include <cerrno>
#include <cstdlib>

#include "platform/config.h"
#include "platform/units.h"

namespace stereovp {

namespace {
// Sets exactly one of pc / ps from `text`.
void parse_point(const std::string& flag, const std::string& text, const Symbolizer* symbols,
                 std::optional<uint64_t>& pc, std::optional<uint64_t>& ps) {
    if (text.empty()) return;
    if (auto t = parse_duration(text)) {
        ps = t->value();
        return;
    }
    if (std::isdigit(static_cast<unsigned char>(text[0]))) {
        char* end = nullptr;
        errno = 0;
        const unsigned long long v = std::strtoull(text.c_str(), &end, 0);
        if (errno == 0 && end && *end == '\0') {
            pc = v;
            return;
        }
    } else if (symbols) {
        if (auto a = symbols->symbol_address(text)) {
            pc = *a;
            return;
        }
        throw InputError(flag + " " + text + ": no symbol '" + text + "' in the firmware ELF");
    }
    throw InputError(flag + " " + text + ": expected a PC (0x100040), a firmware symbol (main) or a time (1.5ms)");
}
}  // namespace

TraceWindow parse_trace_window(const std::string& start, const std::string& stop, const Symbolizer* symbols) {
    TraceWindow w;
    parse_point("--trace-insn-start", start, symbols, w.start_pc, w.start_ps);
    parse_point("--trace-insn-stop", stop, symbols, w.stop_pc, w.stop_ps);
    if (w.start_ps && w.stop_ps && *w.stop_ps < *w.start_ps)
        throw InputError("--trace-insn-stop " + stop + " is before --trace-insn-start " + start);
    return w;
}

}  // namespace stereovp
