// SHA-256 (FIPS 180-4), for content keys of the config cache.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace stereovp {

/// @brief Incremental SHA-256: update() any number of times, then hex_digest() once.
class Sha256 {
public:
    Sha256();
    void update(const void* data, std::size_t length);
    void update(std::string_view text) { update(text.data(), text.size()); }
    /// Lower-case hexadecimal digest (64 characters); finishes the hash.
    std::string hex_digest();

private:
    void block(const uint8_t* p);
    uint32_t state_[8];
    uint8_t buffer_[64];
    std::size_t buffered_ = 0;
    uint64_t bytes_ = 0;
};

}  // namespace stereovp
