// lr_check: the left-right validation kernel's line stream; DELTA and
// MAX_DISPARITY are latched at ap_start like WIDTH/HEIGHT.
#include <algorithm>
#include <optional>

#include "models/accel/hls_block_registry.h"
#include "models/kernels/validation.h"
#include "stereovp/model/lr_check.h"

namespace stereovp {

namespace {

namespace lr = regs::lr_check;

class LrCheckBlock : public StreamBlock {
public:
    using Model = model::lr_check::Model;

    LrCheckBlock(const std::string& name, const Model::Params& p) : StreamBlock(name.c_str(), hls_block_spec<Model>(p)) {
        params_.max_disparity = synthesised_ = p.max_disparity;
        regs().set(lr::MAX_DISPARITY::offset, unsigned(synthesised_));
        watch_parameter(lr::DELTA::offset);
        watch_parameter(lr::MAX_DISPARITY::offset);
    }

private:
    void latch_parameters() override {
        // DELTA = 0 would reject every pixel; the kernel needs 1..255, so 0 reads as 1.
        const auto delta = regs().get(lr::DELTA::offset) & lr::DELTA::VALUE::mask;
        params_.delta = delta ? int(delta) : 1;
        // A run-time range above the synthesised one acts as the synthesised range.
        params_.max_disparity = std::min(int(regs().get(lr::MAX_DISPARITY::offset) & lr::MAX_DISPARITY::VALUE::mask),
                                         synthesised_);
    }
    void begin_frame(int width, int) override { stream_.emplace(params_, width); }
    void process_line(const std::vector<const uint8_t*>& in) override { produce(0, stream_->push(in[0], in[1])); }
    void end_frame() override {}

    kernels::ValidationParams params_;
    int synthesised_ = 0;
    std::optional<kernels::ValidationStream> stream_;
};

}  // namespace

STEREOVP_REGISTER_HLS_BLOCK(lr_check, LrCheckBlock);

}  // namespace stereovp
