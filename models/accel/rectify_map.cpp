// rectify_map: xf::InitUndistortRectifyMapInverse's kernel as a source block:
// no input stream, one map line of each map per W x II cycles. CAMERA_MATRIX,
// DIST_COEFFS and INV_ROTATION (Q12.20 words) are latched at ap_start.
#include <optional>

#include "models/accel/hls_block_registry.h"
#include "models/kernels/rectify_map.h"
#include "stereovp/model/rectify_map.h"

namespace stereovp {

namespace {

namespace rm = regs::rectify_map;

class RectifyMapBlock : public StreamBlock {
public:
    using Model = model::rectify_map::Model;

    RectifyMapBlock(const std::string& name, const Model::Params& p)
        : StreamBlock(name.c_str(), hls_block_spec<Model>(p)) {
        params_.dist_coeffs = p.dist_coeffs;
        params_.frac_bits = p.frac_bits;
        params_.wide = p.wide;
        params_.max_width = p.max_width;
        params_.max_height = p.max_height;
        params_.validate();
        for (uint32_t array : {rm::CAMERA_MATRIX::offset, rm::DIST_COEFFS::offset, rm::INV_ROTATION::offset})
            watch_parameter(array);
    }

private:
    void latch_parameters() override {
        auto words = [this](uint32_t array, uint32_t count, int32_t* out) {
            for (uint32_t i = 0; i < count; ++i) out[i] = static_cast<int32_t>(regs().get(array, i));
        };
        words(rm::CAMERA_MATRIX::offset, rm::CAMERA_MATRIX::count, inputs_.camera);
        words(rm::DIST_COEFFS::offset, rm::DIST_COEFFS::count, inputs_.dist);
        words(rm::INV_ROTATION::offset, rm::INV_ROTATION::count, inputs_.inv_rotation);
    }
    void begin_frame(int width, int) override {
        rows_.emplace(inputs_, params_, width);
        mapx_.resize(std::size_t(width));
        mapy_.resize(std::size_t(width));
        row_ = 0;
    }
    void process_line(const std::vector<const uint8_t*>&) override {
        rows_->line(row_++, mapx_.data(), mapy_.data());
        produce(0, mapx_.data());
        produce(1, mapy_.data());
    }
    void end_frame() override {}

    kernels::RectifyMapParams params_;
    kernels::RectifyMapInputs inputs_;
    std::optional<kernels::RectifyMapRows> rows_;
    std::vector<float> mapx_, mapy_;
    int row_ = 0;
};

}  // namespace

STEREOVP_REGISTER_HLS_BLOCK(rectify_map, RectifyMapBlock);

}  // namespace stereovp
