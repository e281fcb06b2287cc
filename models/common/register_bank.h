#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "models/common/register_spec.h"

namespace stereovp {

/// @brief Storage and access semantics for a block's register file.
///
/// Built from the generated RegisterSpec table; device behaviour is attached
/// as callbacks per register (after a write, before a read), never as a decode
/// switch in the model. Accesses of 1, 2 or 4 bytes inside a register are
/// supported (the GIC needs byte access). An aligned 8-byte access is served
/// as two 4-byte accesses, low word first, as a 32-bit register slave sees it
/// behind the interconnect's width converter. Anything else is an error
/// reply. Offsets without a register answer as the window's ReservedOffsets
/// policy says.
class RegisterBank {
public:
    enum class Status { ok, unmapped, bad_size };

    /// Called after the access semantics have been applied; `old` is the value
    /// before the write, `written` the raw data lanes the master wrote.
    using WriteHook = std::function<void(uint32_t index, uint32_t old, uint32_t written)>;
    /// Called before a read; may update the stored value (e.g. FIFO pop).
    using ReadHook = std::function<void(uint32_t index)>;

    RegisterBank(std::string name, const RegisterSpec* specs, std::size_t count,
                 ReservedOffsets reserved = ReservedOffsets::error);
    template <std::size_t N>
    RegisterBank(std::string name, const RegisterSpec (&specs)[N], ReservedOffsets reserved = ReservedOffsets::error)
        : RegisterBank(std::move(name), specs, N, reserved) {}

    void reset();

    /// Value of register `spec_offset` (element `index` for arrays).
    uint32_t get(uint32_t spec_offset, uint32_t index = 0) const;
    /// Set a value from the device side, bypassing access semantics.
    void set(uint32_t spec_offset, uint32_t value, uint32_t index = 0);
    void set_bits(uint32_t spec_offset, uint32_t bits, uint32_t index = 0);
    void clear_bits(uint32_t spec_offset, uint32_t bits, uint32_t index = 0);

    void on_write(uint32_t spec_offset, WriteHook hook);
    void on_read(uint32_t spec_offset, ReadHook hook);

    Status read(uint64_t offset, uint8_t* data, unsigned length);
    Status write(uint64_t offset, const uint8_t* data, unsigned length);

    const std::string& name() const { return name_; }

private:
    struct Slot {
        const RegisterSpec* spec;
        uint32_t index;
        uint32_t value;
    };
    Status read_word(uint64_t offset, uint8_t* data, unsigned length);
    Status write_word(uint64_t offset, const uint8_t* data, unsigned length);
    Slot* find(uint64_t offset);
    const Slot* find(uint64_t offset) const;
    Slot& slot(uint32_t spec_offset, uint32_t index);
    const Slot& slot(uint32_t spec_offset, uint32_t index) const;

    std::string name_;
    ReservedOffsets reserved_;
    std::vector<Slot> slots_;  // sorted by address
    std::vector<std::pair<const RegisterSpec*, WriteHook>> write_hooks_;
    std::vector<std::pair<const RegisterSpec*, ReadHook>> read_hooks_;
};

}  // namespace stereovp
