#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace stereovp {

/// @brief What the GDB server needs from a stopped core. Every call happens
/// while the core is stopped, so simulated time does not move.
class GdbTarget {
public:
    enum class Watch { write = 2, read = 3, access = 4 };  ///< Z2/Z3/Z4

    virtual ~GdbTarget() = default;
    /// The target description (qXfer:features:read:target.xml).
    virtual std::string target_xml() const = 0;
    /// Register `regno` of target_xml() as little-endian bytes; false if there is none.
    virtual bool read_register(int regno, std::vector<uint8_t>& bytes) = 0;
    virtual bool write_register(int regno, const std::vector<uint8_t>& bytes) = 0;
    /// The registers GDB's `g` packet carries, in order.
    virtual int general_register_count() const = 0;
    /// RAM directly, anything else through the bus's debug transport.
    virtual bool read_memory(uint64_t address, uint8_t* data, std::size_t n) = 0;
    virtual bool write_memory(uint64_t address, const uint8_t* data, std::size_t n) = 0;
    /// Z0/Z1 (software and hardware breakpoints are the same here).
    virtual bool set_breakpoint(uint64_t address, bool insert) = 0;
    virtual bool set_watchpoint(Watch kind, uint64_t address, uint64_t length, bool insert) = 0;
    /// `monitor ...`: text for the console, or "" for an unknown command.
    virtual std::string monitor(const std::string& command) = 0;
};

}  // namespace stereovp
