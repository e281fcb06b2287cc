#pragma once
// Reads a fuzzer's byte string as a sequence of small fields; past its end
// every field reads as zero, so any input is a valid program of the harness.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace stereovp::fuzz {

class FuzzInput {
public:
    FuzzInput(const uint8_t* data, std::size_t size) : data_(data), size_(size) {}

    bool empty() const { return pos_ >= size_; }
    std::size_t remaining() const { return empty() ? 0 : size_ - pos_; }

    template <typename T>
    T take() {
        T v{};
        const std::size_t n = remaining() < sizeof(T) ? remaining() : sizeof(T);
        if (n) std::memcpy(&v, data_ + pos_, n);
        pos_ += n;
        return v;
    }
    /// The rest of the input.
    std::string rest() {
        std::string s = empty() ? std::string() : std::string(reinterpret_cast<const char*>(data_ + pos_), remaining());
        pos_ = size_;
        return s;
    }

private:
    const uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

}  // namespace stereovp::fuzz
