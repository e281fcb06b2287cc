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
///
/// Same-instant precedence: a TLM model has no clock edge at which a
/// hardware event and a bus access meet, so the bank takes a time source and
/// calls two changes of a register at the same instant simultaneous, as the
/// generated RTL (gen/templates/axil_regs.v.j2) does two in one clock cycle,
/// whatever order the simulation calls them in, on RegisterSpec::hw_first bits:
/// the bus access, then the hardware changes (set_bits, clear_bits), so an
/// interrupt bit set as software toggles or clears it stays set. The other
/// bits change in call order: a hardware change after a bus access at its
/// instant may be its zero-time consequence (a refused start clears AP_START),
/// so the RTL's software-first rule for that order is not modelled. A read returns the current value and clears only the rc bits it
/// returns, and later changes of that instant start from what it returned, so
/// each event is seen by one read. Without a time source every call is an
/// instant of its own.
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

    /// The current simulated instant in any unit (a StreamBlock's is the
    /// picosecond, a bus access at its annotated time), for the precedence
    /// above; called on every access and hardware change.
    void set_instant_source(std::function<uint64_t()> now) { now_ = std::move(now); }

    void on_write(uint32_t spec_offset, WriteHook hook);
    /// A read hook with a side effect (a FIFO pop, an acknowledge): bus reads only.
    void on_read(uint32_t spec_offset, ReadHook hook);
    /// A read hook that only computes the value a read returns (a status
    /// view): a debugger's peek runs it too.
    void on_read_view(uint32_t spec_offset, ReadHook hook);

    Status read(uint64_t offset, uint8_t* data, unsigned length);
    Status write(uint64_t offset, const uint8_t* data, unsigned length);
    /// A debugger's read: what a bus read would return at this moment, without
    /// its side effects (only view hooks run, no rc bit clears). A register
    /// whose read has a side effect (a FIFO pop, GICC_IAR) shows the value its
    /// last bus read returned.
    Status peek(uint64_t offset, uint8_t* data, unsigned length);

    const std::string& name() const { return name_; }

private:
    /// x -> ((x & ~assign) | value) ^ toggle: what a bus access or the
    /// hardware does to a register at an instant (`value` lies within `assign`).
    struct Change {
        uint32_t assign = 0, value = 0, toggle = 0;
        uint32_t apply(uint32_t x) const { return ((x & ~assign) | value) ^ toggle; }
        /// This change, then `next`.
        Change then(const Change& next) const;
    };
    struct Slot {
        const RegisterSpec* spec;
        uint32_t index;
        uint32_t value;
        // The current instant: the value before it and its changes so far.
        uint64_t instant = ~uint64_t{0};
        uint32_t start = 0;
        Change hw, bus;
    };
    /// Starts `s`'s record of an instant at its current value (when time has
    /// moved on, on `restart`, or always without a time source).
    void begin_instant(Slot& s, bool restart = false);
    /// Adds a change of this instant and recomputes the value with the precedence.
    void change(Slot& s, const Change& c, bool by_hardware);
    /// A bus read, or a debugger's peek (view hooks only, no rc clears).
    Status read_words(uint64_t offset, uint8_t* data, unsigned length, bool peek);
    Status read_word(uint64_t offset, uint8_t* data, unsigned length, bool peek);
    Status write_word(uint64_t offset, const uint8_t* data, unsigned length);
    Slot* find(uint64_t offset);
    const Slot* find(uint64_t offset) const;
    Slot& slot(uint32_t spec_offset, uint32_t index);
    const Slot& slot(uint32_t spec_offset, uint32_t index) const;

    std::string name_;
    ReservedOffsets reserved_;
    std::vector<Slot> slots_;  // sorted by address
    std::vector<std::pair<const RegisterSpec*, WriteHook>> write_hooks_;
    struct ReadHookEntry {
        const RegisterSpec* spec;
        ReadHook hook;
        bool view;
    };
    std::vector<ReadHookEntry> read_hooks_;
    std::function<uint64_t()> now_;
};

}  // namespace stereovp
