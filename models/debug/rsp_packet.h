#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace stereovp::rsp {

/// "$payload#xx" with '$', '#', '}' and '*' escaped as the GDB remote protocol requires.
std::string frame(std::string_view payload);

/// Lower-case hex of bytes, and back (nullopt for odd length or a non-hex digit).
std::string to_hex(const uint8_t* data, std::size_t n);
std::string to_hex(std::string_view text);
std::optional<std::vector<uint8_t>> from_hex(std::string_view hex);
/// A hex number as in "m1000,4"; nullopt for anything else.
std::optional<uint64_t> parse_hex(std::string_view hex);

/// @brief Splits the byte stream from GDB into packets, acks and Ctrl-C.
class Decoder {
public:
    enum class Event { none, packet, interrupt, bad_checksum };
    /// Feeds one byte; on Event::packet the payload (unescaped) is in packet().
    Event feed(char c);
    const std::string& packet() const { return payload_; }

private:
    enum class State { idle, body, escape, checksum1, checksum2 };
    State state_ = State::idle;
    std::string payload_;
    uint8_t sum_ = 0;
    int checksum_ = 0;
};

}  // namespace stereovp::rsp
