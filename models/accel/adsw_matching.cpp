// adsw_matching: both record streams in, both disparity-word streams out,
// through the ADSW matching kernel's line stream. WEIGHT_LIMIT, SPATIAL_SHIFT
// and MAX_DISPARITY are latched at ap_start. The right-reference map looks
// max_disparity pixels ahead in the left image, so an output pixel waits for
// the window's rows and half its columns plus max_disparity more pixels.
#include <algorithm>
#include <cstring>
#include <optional>

#include "models/accel/hls_block_registry.h"
#include "models/kernels/adsw_matching.h"
#include "stereovp/model/adsw_matching.h"

namespace stereovp {

namespace {

namespace mr = regs::adsw_matching;

class AdswMatchingBlock : public StreamBlock {
public:
    using Model = model::adsw_matching::Model;

    AdswMatchingBlock(const std::string& name, const Model::Params& p)
        : StreamBlock(name.c_str(), hls_block_spec<Model>(p)), synthesised_(p.max_disparity) {
        params_.size = p.window;
        params_.max_disparity = p.max_disparity;
        params_.validate();
        regs().set(mr::MAX_DISPARITY::offset, unsigned(synthesised_));
        set_lag(unsigned(p.window - 1), unsigned(p.window / 2 + p.max_disparity));
        for (uint32_t r : {mr::WEIGHT_LIMIT::offset, mr::SPATIAL_SHIFT::offset, mr::MAX_DISPARITY::offset})
            watch_parameter(r);
    }

private:
    void latch_parameters() override {
        const int k = int(regs().get(mr::WEIGHT_LIMIT::offset) & mr::WEIGHT_LIMIT::VALUE::mask);
        const int s = int(regs().get(mr::SPATIAL_SHIFT::offset) & mr::SPATIAL_SHIFT::VALUE::mask);
        const int d = int(regs().get(mr::MAX_DISPARITY::offset) & mr::MAX_DISPARITY::VALUE::mask);
        params_.weight_limit = std::clamp(k, 1, 6);
        params_.spatial_shift = std::min(s, 4);
        params_.max_disparity = std::min(d, synthesised_);
    }
    void begin_frame(int width, int) override {
        stream_.emplace(params_, width);
        packed_.resize(std::size_t(width));
        left_.resize(std::size_t(width));
        right_.resize(std::size_t(width));
    }
    void process_line(const std::vector<const uint8_t*>& in) override {
        // Records travel as little-endian 16-bit words; copy for alignment.
        std::memcpy(left_.data(), in[0], left_.size() * 2);
        std::memcpy(right_.data(), in[1], right_.size() * 2);
        for (std::size_t x = 0; x < packed_.size(); ++x) packed_[x] = left_[x] | uint32_t(right_[x]) << 16;
        if (const uint32_t* out = stream_->push(packed_.data())) emit(out);
    }
    void end_frame() override {
        while (const uint32_t* out = stream_->flush()) emit(out);
    }
    void emit(const uint32_t* both) {
        for (std::size_t x = 0; x < packed_.size(); ++x) {
            left_[x] = uint16_t(both[x]);
            right_[x] = uint16_t(both[x] >> 16);
        }
        produce(0, left_.data());
        produce(1, right_.data());
    }

    kernels::AdswMatchingParams params_;
    int synthesised_;
    std::optional<kernels::AdswMatchingStream> stream_;
    std::vector<uint32_t> packed_;
    std::vector<uint16_t> left_, right_;
};

}  // namespace

STEREOVP_REGISTER_HLS_BLOCK(adsw_matching, AdswMatchingBlock);

}  // namespace stereovp
