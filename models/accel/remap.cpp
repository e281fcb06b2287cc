// remap: xf::remap's kernel behind the block's registers and streams. The map
// ports take their lines win_rows/2 steps after the image port (output row y
// leaves while source row y + win_rows/2 streams in), so a frame runs
// H + win_rows/2 line steps; `window_misses` in the report counts pixels whose
// source rows had left the window (win_rows too small for the maps).
#include <cstring>
#include <optional>

#include "models/accel/hls_block_registry.h"
#include "models/kernels/remap.h"
#include "stereovp/model/remap.h"

namespace stereovp {

namespace {

class RemapBlock : public StreamBlock {
public:
    using Model = model::remap::Model;

    RemapBlock(const std::string& name, const Model::Params& p) : StreamBlock(name.c_str(), hls_block_spec<Model>(p)) {
        params_.interpolation = p.interpolation == 1 ? kernels::RemapParams::Interpolation::bilinear
                                                     : kernels::RemapParams::Interpolation::nearest;
        params_.win_rows = p.win_rows;
        params_.validate();
        const unsigned lag = unsigned(params_.lag_rows());
        set_lag(lag, 0);
        delay_input(1, lag);  // s_axis_mapx
        delay_input(2, lag);  // s_axis_mapy
    }

private:
    void begin_frame(int width, int height) override {
        stream_.emplace(params_, width, height);
        mapx_.resize(std::size_t(width));
        mapy_.resize(std::size_t(width));
    }
    void process_line(const std::vector<const uint8_t*>& in) override {
        if (in[0]) stream_->push_source(in[0]);
        if (!in[1] || !in[2]) return;
        // Float32 maps travel as little-endian words; copied for alignment.
        std::memcpy(mapx_.data(), in[1], mapx_.size() * sizeof(float));
        std::memcpy(mapy_.data(), in[2], mapy_.size() * sizeof(float));
        produce(0, stream_->push_maps(mapx_.data(), mapy_.data()));
    }
    void end_frame() override { misses_ += stream_->stats().window_misses; }
    void report_extra(nlohmann::json& r) const override { r["window_misses"] = misses_; }

    kernels::RemapParams params_;
    std::optional<kernels::RemapStream> stream_;
    std::vector<float> mapx_, mapy_;
    uint64_t misses_ = 0;
};

}  // namespace

STEREOVP_REGISTER_HLS_BLOCK(remap, RemapBlock);

}  // namespace stereovp
