// ARM semihosting calls with arbitrary operations and parameters against a
// 64 KiB guest memory whose contents the input also gives: every call returns
// (no exception, no allocation the guest sizes), and a pointer outside the
// memory is reported, never followed.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "models/cpu/semihosting.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

constexpr uint64_t kBase = 0x40000000;
constexpr uint64_t kSize = 64 * 1024;

class Guest : public stereovp::Semihosting::Host {
public:
    std::vector<uint8_t> memory = std::vector<uint8_t>(kSize, 0);
    uint64_t time_ps = 0;
    std::size_t output_bytes = 0;

    bool inside(uint64_t a, uint64_t n) const { return a >= kBase && a - kBase <= kSize && n <= kSize - (a - kBase); }
    bool read_memory(uint64_t a, void* d, uint64_t n) override {
        if (!inside(a, n)) return false;
        if (n) std::memcpy(d, &memory[a - kBase], n);
        return true;
    }
    bool write_memory(uint64_t a, const void* d, uint64_t n) override {
        if (!inside(a, n)) return false;
        if (n) std::memcpy(&memory[a - kBase], d, n);
        return true;
    }
    uint64_t now_ps() override { return time_ps; }
    void output(int fd, std::string_view text) override {
        if (fd != 1 && fd != 2) std::abort();
        output_bytes += text.size();
    }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    stereovp::fuzz::FuzzInput in(data, size);
    Guest guest;
    // Parameter blocks and strings first: the guest memory's first bytes.
    const uint16_t preset = in.take<uint16_t>();
    for (uint16_t i = 0; i < preset && !in.empty(); ++i) guest.memory[i % kSize] = in.take<uint8_t>();
    stereovp::Semihosting semihosting;
    while (!in.empty()) {
        const uint32_t op = in.take<uint8_t>();
        // Parameters mostly inside the memory, sometimes anywhere.
        const uint16_t offset = in.take<uint16_t>();
        const uint64_t param = (offset & 1) ? in.take<uint64_t>() : kBase + (offset & (kSize - 1));
        guest.time_ps += in.take<uint32_t>();
        const std::size_t before = guest.output_bytes;
        const stereovp::Semihosting::Result r = semihosting.call(op, param, guest);
        // No call writes more than the 1 MiB the model allows a string or buffer.
        if (guest.output_bytes - before > (1u << 20)) std::abort();
        if (r.exit && !r.bad_pointer && (r.exit_code < 0 || r.exit_code > 255)) std::abort();
        if (r.exit || r.bad_pointer) break;  // the CPU stops here
    }
    return 0;
}
