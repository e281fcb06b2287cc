// hamming_correlation: two census streams in, both winner-take-all disparity
// streams out, through the correlation kernel's line stream; MAX_DISPARITY
// (reset: the synthesised max_disparity) is latched at ap_start.
#include <algorithm>
#include <cstring>
#include <optional>

#include "models/accel/hls_block_registry.h"
#include "models/kernels/correlation.h"
#include "stereovp/model/hamming_correlation.h"

namespace stereovp {

namespace {

namespace hr = regs::hamming_correlation;

class HammingBlock : public StreamBlock {
public:
    using Model = model::hamming_correlation::Model;

    HammingBlock(const std::string& name, const Model::Params& p)
        : StreamBlock(name.c_str(), hls_block_spec<Model>(p)) {
        params_.max_disparity = synthesised_ = p.max_disparity;
        params_.validate();
        regs().set(hr::MAX_DISPARITY::offset, unsigned(synthesised_));
        watch_parameter(hr::MAX_DISPARITY::offset);
    }

private:
    // A run-time range above the synthesised one searches the synthesised range.
    void latch_parameters() override {
        const int d = std::min(int(regs().get(hr::MAX_DISPARITY::offset) & hr::MAX_DISPARITY::VALUE::mask), synthesised_);
        if (d != params_.max_disparity) stream_.reset();
        params_.max_disparity = d;
    }
    void begin_frame(int width, int) override {
        if (!stream_ || width_ != width) stream_.emplace(params_, width);
        width_ = width;
    }
    void process_line(const std::vector<const uint8_t*>& in) override {
        // Census codes travel as little-endian 64-bit words; copy for alignment.
        left_.resize(std::size_t(width_));
        right_.resize(std::size_t(width_));
        std::memcpy(left_.data(), in[0], left_.size() * 8);
        std::memcpy(right_.data(), in[1], right_.size() * 8);
        const auto lines = stream_->push(left_.data(), right_.data());
        produce(0, lines.left_to_right);
        produce(1, lines.right_to_left);
    }
    void end_frame() override {}

    kernels::CorrelationParams params_;
    int synthesised_ = 0;
    std::optional<kernels::CorrelationStream> stream_;
    std::vector<uint64_t> left_, right_;
    int width_ = 0;
};

}  // namespace

STEREOVP_REGISTER_HLS_BLOCK(hamming_correlation, HammingBlock);

}  // namespace stereovp
