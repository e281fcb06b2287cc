// The stereo blocks that take one line of each view (or of each disparity
// map) per step: a StreamBlock around a kernel line stream fed with both
// lines. PairMatchBlock packs two record lines into one word per pixel for a
// matcher's stream and splits its packed output into both maps' words;
// MapPairBlock hands both 16-bit map lines to a refinement stream that emits
// one 8-bit line.
#pragma once
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "models/accel/stream_block.h"

namespace stereovp {

/// @brief Records of type Rec in on two ports, two 16-bit maps out; Stream
/// takes Packed words (left record low, right record high) and returns words
/// with the left map's word in the low 16 bits and the right map's above.
template <typename M, typename Stream, typename KParams, typename Rec, typename Packed, typename Out>
class PairMatchBlock : public StreamBlock {
public:
    using Model = M;

protected:
    PairMatchBlock(const std::string& name, const typename M::Params& p, const KParams& kernel)
        : StreamBlock(name.c_str(), hls_block_spec<M>(p)), kernel_(kernel) {
        kernel_.validate();
    }
    /// Kernel parameters latched at ap_start.
    KParams& kernel_params() { return kernel_; }

private:
    static constexpr unsigned kRecBits = 8 * sizeof(Rec);

    void begin_frame(int width, int) override {
        stream_.emplace(kernel_, width);
        const std::size_t w = std::size_t(width);
        packed_.resize(w);
        left_.resize(w);
        right_.resize(w);
        out_left_.resize(w);
        out_right_.resize(w);
    }
    void process_line(const std::vector<const uint8_t*>& in) override {
        // Records travel as little-endian words; copy for alignment.
        std::memcpy(left_.data(), in[0], left_.size() * sizeof(Rec));
        std::memcpy(right_.data(), in[1], right_.size() * sizeof(Rec));
        for (std::size_t x = 0; x < packed_.size(); ++x) packed_[x] = left_[x] | Packed(right_[x]) << kRecBits;
        if (const Out* out = stream_->push(packed_.data())) emit(out);
    }
    void end_frame() override {
        while (const Out* out = stream_->flush()) emit(out);
    }
    void emit(const Out* both) {
        for (std::size_t x = 0; x < packed_.size(); ++x) {
            out_left_[x] = uint16_t(both[x]);
            out_right_[x] = uint16_t(both[x] >> 16);
        }
        produce(0, out_left_.data());
        produce(1, out_right_.data());
    }

    KParams kernel_;
    std::optional<Stream> stream_;
    std::vector<Packed> packed_;
    std::vector<Rec> left_, right_;
    std::vector<uint16_t> out_left_, out_right_;
};

/// @brief Two 16-bit map streams in, one 8-bit map out through Stream's
/// push(left, right) and flush().
template <typename M, typename Stream, typename KParams>
class MapPairBlock : public StreamBlock {
public:
    using Model = M;

protected:
    MapPairBlock(const std::string& name, const typename M::Params& p, const KParams& kernel)
        : StreamBlock(name.c_str(), hls_block_spec<M>(p)), kernel_(kernel) {
        kernel_.validate();
    }
    /// Kernel parameters latched at ap_start.
    KParams& kernel_params() { return kernel_; }

private:
    void begin_frame(int width, int) override {
        stream_.emplace(kernel_, width);
        left_.resize(std::size_t(width));
        right_.resize(std::size_t(width));
    }
    void process_line(const std::vector<const uint8_t*>& in) override {
        // Disparity words travel as little-endian 16-bit words; copy for alignment.
        std::memcpy(left_.data(), in[0], left_.size() * 2);
        std::memcpy(right_.data(), in[1], right_.size() * 2);
        if (const uint8_t* out = stream_->push(left_.data(), right_.data())) produce(0, out);
    }
    void end_frame() override {
        while (const uint8_t* out = stream_->flush()) produce(0, out);
    }

    KParams kernel_;
    std::optional<Stream> stream_;
    std::vector<uint16_t> left_, right_;
};

}  // namespace stereovp
