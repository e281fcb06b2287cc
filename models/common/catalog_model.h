// What the generated model headers (build/gen/cxx/stereovp/model/<type>.h) are
// made of: stream ports, line buffers, resources, and the arithmetic of the
// catalog's expression language with Python's semantics (gen/expr.py), so a
// formula gives the same number here as in the validator.
#pragma once
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

namespace stereovp::catalog {

enum class PortDir { in, out };

/// @brief One AXI4-Stream port of a block type.
struct StreamPort {
    std::string name;  ///< AMBA name: s_axis* (in) or m_axis* (out)
    PortDir dir;
    unsigned width;  ///< TDATA bits
    /// Bytes per beat; a beat carries one pixel (or code, or disparity).
    unsigned bytes() const { return (width + 7) / 8; }
};

/// RAMB18 primitives for one line-buffer memory of `depth` words of `width`
/// bits: the cheapest tiling over the RAMB18 aspect ratios (16Kx1 .. 512x36).
/// gen/resources.py bram18k_shape() computes the same (tests check both
/// against the primitive's data sheet shapes; Yosys checks the RTL).
inline int bram18k_count(int depth, int width) {
    if (depth <= 0 || width <= 0) return 0;
    static constexpr int shapes[][2] = {{16384, 1}, {8192, 2}, {4096, 4}, {2048, 9}, {1024, 18}, {512, 36}};
    int best = -1;
    for (const auto& s : shapes) {
        const int n = ((depth + s[0] - 1) / s[0]) * ((width + s[1] - 1) / s[1]);
        if (best < 0 || n < best) best = n;
    }
    return best;
}

/// @brief A block's line buffer: `rows` image rows in one memory of `depth`
/// words (one per column) of rows x bits, so one read returns a window column;
/// `count` identical memories (an HLS array partitioned per row, image, ...).
struct LineBuffer {
    std::string name;
    int rows = 0;
    int depth = 0;
    int bits = 0;
    int count = 1;
    int bram18k() const { return count > 0 && rows > 0 && bits > 0 ? count * bram18k_count(depth, rows * bits) : 0; }
    nlohmann::json report() const {
        return {{"name", name}, {"count", count}, {"rows", rows}, {"depth", depth}, {"bits", bits}, {"bram18k", bram18k()}};
    }
};

/// @brief Pre-synthesis resource estimate of one instance.
struct Resources {
    std::vector<LineBuffer> line_buffers;
    int bram18k = 0;
    std::optional<std::int64_t> lut, ff, dsp;  ///< absent when the catalog has no formula
    nlohmann::json report() const {
        nlohmann::json j = {{"bram18k", bram18k}};
        if (lut) j["lut"] = *lut;
        if (ff) j["ff"] = *ff;
        if (dsp) j["dsp"] = *dsp;
        return j;
    }
};

/// Assigns c[key] to `out` when present and not null; returns whether it did.
template <typename T>
bool read(const nlohmann::json& c, const char* key, T& out) {
    const auto it = c.find(key);
    if (it == c.end() || it->is_null()) return false;
    out = it->template get<T>();
    return true;
}
template <typename T>
bool read(const nlohmann::json& c, const char* key, std::optional<T>& out) {
    const auto it = c.find(key);
    if (it == c.end() || it->is_null()) return false;
    out = it->template get<T>();
    return true;
}

// ---- the expression language (gen/expr.py) ---------------------------------

/// A parameter as an operand: integers widen to int64_t, floats to double.
template <typename T>
constexpr auto num(T v) {
    if constexpr (std::is_floating_point_v<T>) return static_cast<double>(v);
    else return static_cast<std::int64_t>(v);
}

/// An enum parameter as an operand: compared with string constants.
inline const std::string& num(const std::string& v) { return v; }

/// gen/expr.py's bram18k(depth, width): one memory's RAMB18 primitives.
inline std::int64_t bram18k(std::int64_t depth, std::int64_t width) {
    return bram18k_count(static_cast<int>(depth), static_cast<int>(width));
}

inline double truediv(double a, double b) { return a / b; }

inline std::int64_t floordiv(std::int64_t a, std::int64_t b) {
    const std::int64_t q = a / b;
    return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}
inline double floordiv(double a, double b) { return std::floor(a / b); }

inline std::int64_t mod(std::int64_t a, std::int64_t b) {
    const std::int64_t r = a % b;
    return (r != 0 && ((r < 0) != (b < 0))) ? r + b : r;
}
inline double mod(double a, double b) { return a - b * std::floor(a / b); }

inline std::int64_t power(std::int64_t a, std::int64_t b) {
    std::int64_t r = 1;
    for (std::int64_t i = 0; i < b; ++i) r *= a;
    return r;
}
inline double power(double a, double b) { return std::pow(a, b); }

inline std::int64_t ceil(double x) { return static_cast<std::int64_t>(std::ceil(x)); }
inline std::int64_t floor(double x) { return static_cast<std::int64_t>(std::floor(x)); }

template <typename A, typename B>
constexpr auto min(A a, B b) {
    using C = std::common_type_t<A, B>;
    return C(a) < C(b) ? C(a) : C(b);
}
template <typename A, typename B, typename... R>
constexpr auto min(A a, B b, R... rest) { return min(min(a, b), rest...); }
template <typename A, typename B>
constexpr auto max(A a, B b) {
    using C = std::common_type_t<A, B>;
    return C(a) < C(b) ? C(b) : C(a);
}
template <typename A, typename B, typename... R>
constexpr auto max(A a, B b, R... rest) { return max(max(a, b), rest...); }

template <typename T>
constexpr T abs(T v) { return v < 0 ? -v : v; }

/// Bits to index x entries (Verilog $clog2).
constexpr std::int64_t clog2(std::int64_t x) {
    std::int64_t n = 0;
    while ((std::int64_t{1} << n) < x) ++n;
    return n;
}
/// Bits to hold the value x (at least 1).
constexpr std::int64_t bits(std::int64_t x) {
    std::int64_t n = 0;
    while (x > 0) {
        ++n;
        x >>= 1;
    }
    return n > 0 ? n : 1;
}

}  // namespace stereovp::catalog
