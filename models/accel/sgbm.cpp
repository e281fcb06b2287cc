// sgbm: xf::SemiGlobalBM's kernel behind the block's registers and streams.
// A pixel takes 2 x ndisp / parallel_units cycles (the catalog's check makes
// ii at least that); an output pixel waits for its census window, 2 rows and
// 2 pixels. P1 and P2 are latched at ap_start; a start with P1 >= P2 or
// P2 > 100 (outside xf's 8-bit arithmetic) is rejected.
#include <optional>

#include "models/accel/hls_block_registry.h"
#include "models/kernels/sgbm.h"
#include "stereovp/model/sgbm.h"

namespace stereovp {

namespace {

namespace sg = regs::sgbm;

class SgbmBlock : public StreamBlock {
public:
    using Model = model::sgbm::Model;

    SgbmBlock(const std::string& name, const Model::Params& p) : StreamBlock(name.c_str(), hls_block_spec<Model>(p)) {
        params_.num_disparities = p.ndisp;
        params_.directions = p.directions;
        params_.validate();
        set_lag(2, 2);
        watch_parameter(sg::P1::offset);
        watch_parameter(sg::P2::offset);
    }

private:
    void latch_parameters() override {
        params_.p1 = int(regs().get(sg::P1::offset) & sg::P1::VALUE::mask);
        params_.p2 = int(regs().get(sg::P2::offset) & sg::P2::VALUE::mask);
    }
    bool accept_parameters() override { return params_.p1 < params_.p2 && params_.p2 <= 100; }
    void begin_frame(int width, int) override { stream_.emplace(params_, width); }
    void process_line(const std::vector<const uint8_t*>& in) override {
        if (const uint8_t* line = stream_->push(in[0], in[1])) produce(0, line);
    }
    void end_frame() override {
        while (const uint8_t* line = stream_->flush()) produce(0, line);
    }

    kernels::SgbmParams params_;
    std::optional<kernels::SgbmStream> stream_;
};

}  // namespace

STEREOVP_REGISTER_HLS_BLOCK(sgbm, SgbmBlock);

}  // namespace stereovp
