// stereo_bm: xf::StereoBM's kernel behind the block's registers and streams.
// A pixel takes ndisp / parallel_units cycles (the catalog's check makes ii at
// least that); an output pixel waits for the prefilter's row and pixel and the
// SAD window's r rows and pixels (r = window / 2). PRE_FILTER_CAP,
// MIN_DISPARITY, UNIQUENESS_RATIO and TEXTURE_THRESHOLD are latched at ap_start.
#include <optional>

#include "models/accel/hls_block_registry.h"
#include "models/kernels/stereo_bm.h"
#include "stereovp/model/stereo_bm.h"

namespace stereovp {

namespace {

namespace sr = regs::stereo_bm;

class StereoBMBlock : public StreamBlock {
public:
    using Model = model::stereo_bm::Model;

    StereoBMBlock(const std::string& name, const Model::Params& p) : StreamBlock(name.c_str(), hls_block_spec<Model>(p)) {
        params_.window = p.window;
        params_.num_disparities = p.ndisp;
        params_.validate();
        const unsigned r = unsigned(p.window / 2);
        set_lag(r + 1, r + 1);
        for (uint32_t reg : {sr::PRE_FILTER_CAP::offset, sr::MIN_DISPARITY::offset, sr::UNIQUENESS_RATIO::offset,
                             sr::TEXTURE_THRESHOLD::offset})
            watch_parameter(reg);
    }

private:
    void latch_parameters() override {
        const auto cap = regs().get(sr::PRE_FILTER_CAP::offset) & sr::PRE_FILTER_CAP::VALUE::mask;
        params_.pre_filter_cap = cap ? int(cap) : 1;
        params_.min_disparity = int(regs().get(sr::MIN_DISPARITY::offset) & sr::MIN_DISPARITY::VALUE::mask);
        params_.uniqueness_ratio = int(regs().get(sr::UNIQUENESS_RATIO::offset) & sr::UNIQUENESS_RATIO::VALUE::mask);
        params_.texture_threshold = int(regs().get(sr::TEXTURE_THRESHOLD::offset) & sr::TEXTURE_THRESHOLD::VALUE::mask);
    }
    // A search reaching past 4095 has no Q12.4 code.
    bool accept_parameters() override { return params_.min_disparity + params_.num_disparities <= 4096; }
    void begin_frame(int width, int) override { stream_.emplace(params_, width); }
    void process_line(const std::vector<const uint8_t*>& in) override {
        if (const uint16_t* line = stream_->push(in[0], in[1])) produce(0, line);
    }
    void end_frame() override {
        while (const uint16_t* line = stream_->flush()) produce(0, line);
    }

    kernels::StereoBMParams params_;
    std::optional<kernels::StereoBMStream> stream_;
};

}  // namespace

STEREOVP_REGISTER_HLS_BLOCK(stereo_bm, StereoBMBlock);

}  // namespace stereovp
