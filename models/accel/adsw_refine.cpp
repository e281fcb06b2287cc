// adsw_refine: both matching maps in, the refined left map out, through the
// refinement kernel's line stream; DELTA, SEG_TOLERANCE and MIN_VOTES are
// latched at ap_start. The inpainting needs the whole voted row, so an output
// row waits one input row more than the vote window alone would.
#include <algorithm>
#include <cstring>
#include <optional>

#include "models/accel/hls_block_registry.h"
#include "models/kernels/adsw_refine.h"
#include "stereovp/model/adsw_refine.h"

namespace stereovp {

namespace {

namespace rr = regs::adsw_refine;

class AdswRefineBlock : public StreamBlock {
public:
    using Model = model::adsw_refine::Model;

    AdswRefineBlock(const std::string& name, const Model::Params& p) : StreamBlock(name.c_str(), hls_block_spec<Model>(p)) {
        params_.size = p.vote_window;
        params_.max_disparity = p.max_disparity;
        params_.validate();
        set_lag(unsigned(p.vote_window), 0);
        for (uint32_t r : {rr::DELTA::offset, rr::SEG_TOLERANCE::offset, rr::MIN_VOTES::offset}) watch_parameter(r);
    }

private:
    void latch_parameters() override {
        const int delta = int(regs().get(rr::DELTA::offset) & rr::DELTA::VALUE::mask);
        const int votes = int(regs().get(rr::MIN_VOTES::offset) & rr::MIN_VOTES::VALUE::mask);
        params_.delta = std::max(delta, 1);
        params_.seg_tolerance = int(regs().get(rr::SEG_TOLERANCE::offset) & rr::SEG_TOLERANCE::VALUE::mask);
        params_.min_votes = std::clamp(votes, 1, params_.size * params_.size);
    }
    void begin_frame(int width, int) override {
        stream_.emplace(params_, width);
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

    kernels::AdswRefineParams params_;
    std::optional<kernels::AdswRefineStream> stream_;
    std::vector<uint16_t> left_, right_;
};

}  // namespace

STEREOVP_REGISTER_HLS_BLOCK(adsw_refine, AdswRefineBlock);

}  // namespace stereovp
