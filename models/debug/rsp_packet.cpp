#include "models/debug/rsp_packet.h"

namespace stereovp::rsp {

namespace {
constexpr char kHex[] = "0123456789abcdef";

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}
}  // namespace

std::string frame(std::string_view payload) {
    std::string out = "$";
    uint8_t sum = 0;
    for (char c : payload) {
        if (c == '$' || c == '#' || c == '}' || c == '*') {
            out += '}';
            sum += '}';
            c = static_cast<char>(c ^ 0x20);
        }
        out += c;
        sum += static_cast<uint8_t>(c);
    }
    out += '#';
    out += kHex[sum >> 4];
    out += kHex[sum & 0xF];
    return out;
}

std::string to_hex(const uint8_t* data, std::size_t n) {
    std::string out;
    out.reserve(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
        out += kHex[data[i] >> 4];
        out += kHex[data[i] & 0xF];
    }
    return out;
}

std::string to_hex(std::string_view text) {
    return to_hex(reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

std::optional<std::vector<uint8_t>> from_hex(std::string_view hex) {
    if (hex.size() % 2) return std::nullopt;
    std::vector<uint8_t> out(hex.size() / 2);
    for (std::size_t i = 0; i < out.size(); ++i) {
        const int hi = hex_digit(hex[2 * i]), lo = hex_digit(hex[2 * i + 1]);
        if (hi < 0 || lo < 0) return std::nullopt;
        out[i] = static_cast<uint8_t>(hi << 4 | lo);
    }
    return out;
}

std::optional<uint64_t> parse_hex(std::string_view hex) {
    if (hex.empty() || hex.size() > 16) return std::nullopt;
    uint64_t v = 0;
    for (char c : hex) {
        const int d = hex_digit(c);
        if (d < 0) return std::nullopt;
        v = v << 4 | static_cast<uint64_t>(d);
    }
    return v;
}

Decoder::Event Decoder::feed(char c) {
    switch (state_) {
    case State::idle:
        if (c == '\x03') return Event::interrupt;
        if (c == '$') {
            payload_.clear();
            sum_ = 0;
            state_ = State::body;
        }
        return Event::none;  // '+', '-' and noise between packets
    case State::body:
        if (c == '#') {
            state_ = State::checksum1;
        } else {
            sum_ += static_cast<uint8_t>(c);
            if (c == '}')
                state_ = State::escape;
            else
                payload_ += c;
        }
        return Event::none;
    case State::escape:
        sum_ += static_cast<uint8_t>(c);
        payload_ += static_cast<char>(c ^ 0x20);
        state_ = State::body;
        return Event::none;
    case State::checksum1:
        checksum_ = hex_digit(c) << 4;
        state_ = State::checksum2;
        return Event::none;
    case State::checksum2:
        checksum_ |= hex_digit(c);
        state_ = State::idle;
        return checksum_ == sum_ ? Event::packet : Event::bad_checksum;
    }
    return Event::none;
}

}  // namespace stereovp::rsp
