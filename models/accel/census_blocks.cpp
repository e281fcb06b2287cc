#include "models/accel/census_blocks.h"

#include <algorithm>
#include <cstring>
#include <optional>

#include "models/kernels/census.h"
#include "models/kernels/correlation.h"
#include "models/kernels/mean_filter.h"
#include "models/kernels/median_filter.h"
#include "models/kernels/validation.h"
#include "stereovp/regs/census_transform.h"
#include "stereovp/regs/hamming_correlation.h"
#include "stereovp/regs/lr_check.h"
#include "stereovp/regs/mean_filter.h"
#include "stereovp/regs/median_filter.h"

namespace stereovp {

namespace {

namespace k = kernels;

unsigned clog2(unsigned v) {
    unsigned n = 0;
    while ((1u << n) < v) ++n;
    return n;
}

// The parameters every HLS block's config entry has; window blocks add their line buffers.
StreamBlockParams common_params(const nlohmann::json& c, unsigned window, unsigned depth) {
    StreamBlockParams p;
    p.clock_hz = c.at("clock").get<uint64_t>();
    p.ii = c.at("ii").get<unsigned>();
    p.window = window;
    p.depth = depth;
    p.max_width = c.at("max_width").get<unsigned>();
    p.max_height = c.at("max_height").get<unsigned>();
    if (window > 1)
        p.line_buffers.push_back({"lines", window - 1, p.max_width, c.value("pixel_bits", 8u)});
    return p;
}

/// @brief A k x k window block over one 8-bit stream: mean, census, median.
/// Stream is the kernel's line-streaming class; Out its output pixel type.
template <typename Stream, typename Params, typename Out>
class WindowBlock : public StreamBlock {
public:
    WindowBlock(const nlohmann::json& c, const RegisterSpec* specs, std::size_t n, const HlsLayout& layout,
                unsigned depth)
        : StreamBlock(c.at("name").get<std::string>().c_str(), specs, n, layout,
                      common_params(c, c.at("window").get<unsigned>(), depth)) {
        params_.size = c.at("window").get<int>();
        params_.validate();
        add_input("s_axis", 1);
        add_output("m_axis", sizeof(Out));
    }

private:
    void begin_frame(int width, int) override {
        if (!stream_ || stream_width_ != width) stream_.emplace(params_, width);
        stream_width_ = width;
        stream_->reset();
    }
    void process_line(const std::vector<const uint8_t*>& in) override {
        if (const Out* out = stream_->push(in[0])) produce(0, out);
    }
    void end_frame() override {
        while (const Out* out = stream_->flush()) produce(0, out);
    }

    Params params_;
    std::optional<Stream> stream_;
    int stream_width_ = 0;
};

using MeanBlock = WindowBlock<k::MeanFilterStream, k::MeanParams, uint8_t>;
using CensusBlock = WindowBlock<k::CensusStream, k::CensusParams, uint64_t>;
using MedianBlock = WindowBlock<k::MedianFilterStream, k::MedianParams, uint8_t>;

// A run-time MAX_DISPARITY above the synthesised one searches the synthesised range.
int runtime_max_disparity(RegisterBank& regs, uint32_t offset, uint32_t mask, int synthesised) {
    return std::min(int(regs.get(offset) & mask), synthesised);
}

/// @brief Two census streams in, both winner-take-all disparity streams out;
/// MAX_DISPARITY (reset: the synthesised max_disparity) latched at ap_start.
class HammingBlock : public StreamBlock {
public:
    explicit HammingBlock(const nlohmann::json& c)
        : StreamBlock(c.at("name").get<std::string>().c_str(), regs::hamming_correlation::registers,
                      std::size(regs::hamming_correlation::registers),
                      STEREOVP_HLS_LAYOUT(regs::hamming_correlation), common_params(c, 1, depth(c))) {
        params_.max_disparity = synthesised_ = c.at("max_disparity").get<int>();
        params_.validate();
        regs().set(regs::hamming_correlation::MAX_DISPARITY::offset, unsigned(synthesised_));
        watch_parameter(regs::hamming_correlation::MAX_DISPARITY::offset);
        add_input("s_axis_left", 8);
        add_input("s_axis_right", 8);
        add_output("m_axis_disp_lr", 1);
        add_output("m_axis_disp_rl", 1);
    }
    // Catalog latency: max_disparity + 1 + clog2(census_bits) + 2 (the D-code history and the adder tree).
    static unsigned depth(const nlohmann::json& c) {
        return c.at("max_disparity").get<unsigned>() + 1 + clog2(c.at("census_bits").get<unsigned>()) + 2;
    }

private:
    void latch_parameters() override {
        namespace r = regs::hamming_correlation;
        const int d = runtime_max_disparity(regs(), r::MAX_DISPARITY::offset, r::MAX_DISPARITY::VALUE::mask, synthesised_);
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

    k::CorrelationParams params_;
    int synthesised_ = 0;
    std::optional<k::CorrelationStream> stream_;
    std::vector<uint64_t> left_, right_;
    int width_ = 0;
};

/// @brief Left-right check; DELTA and MAX_DISPARITY latched at ap_start like WIDTH/HEIGHT.
class LrCheckBlock : public StreamBlock {
public:
    explicit LrCheckBlock(const nlohmann::json& c)
        : StreamBlock(c.at("name").get<std::string>().c_str(), regs::lr_check::registers,
                      std::size(regs::lr_check::registers), STEREOVP_HLS_LAYOUT(regs::lr_check),
                      // Catalog latency: max_disparity + 3 (the D_RL delay line).
                      common_params(c, 1, c.at("max_disparity").get<unsigned>() + 3)) {
        params_.max_disparity = synthesised_ = c.at("max_disparity").get<int>();
        regs().set(regs::lr_check::MAX_DISPARITY::offset, unsigned(synthesised_));
        add_input("s_axis_disp_lr", 1);
        add_input("s_axis_disp_rl", 1);
        add_output("m_axis", 1);
        watch_parameter(regs::lr_check::DELTA::offset);
        watch_parameter(regs::lr_check::MAX_DISPARITY::offset);
    }

private:
    void latch_parameters() override {
        // DELTA = 0 would reject every pixel; the kernel needs 1..255, so 0 reads as 1.
        const auto delta = regs().get(regs::lr_check::DELTA::offset) & regs::lr_check::DELTA::VALUE::mask;
        params_.delta = delta ? int(delta) : 1;
        namespace r = regs::lr_check;
        params_.max_disparity =
            runtime_max_disparity(regs(), r::MAX_DISPARITY::offset, r::MAX_DISPARITY::VALUE::mask, synthesised_);
    }
    void begin_frame(int width, int) override { stream_.emplace(params_, width); }
    void process_line(const std::vector<const uint8_t*>& in) override { produce(0, stream_->push(in[0], in[1])); }
    void end_frame() override {}

    k::ValidationParams params_;
    int synthesised_ = 0;
    std::optional<k::ValidationStream> stream_;
};

}  // namespace

bool is_census_block_type(const std::string& type) {
    return type == "mean_filter" || type == "census_transform" || type == "hamming_correlation" ||
           type == "lr_check" || type == "median_filter";
}

std::unique_ptr<StreamBlock> make_census_block(const nlohmann::json& c) {
    const std::string type = c.at("type");
    const unsigned window = c.value("window", 1u);
    // Depths: the `latency` formulas of gen/blocks/<type>.yaml.
    if (type == "mean_filter")
        return std::make_unique<MeanBlock>(c, regs::mean_filter::registers, std::size(regs::mean_filter::registers),
                                           STEREOVP_HLS_LAYOUT(regs::mean_filter), window + 3);
    if (type == "census_transform")
        return std::make_unique<CensusBlock>(c, regs::census_transform::registers,
                                             std::size(regs::census_transform::registers),
                                             STEREOVP_HLS_LAYOUT(regs::census_transform), window + 2);
    if (type == "median_filter")
        return std::make_unique<MedianBlock>(c, regs::median_filter::registers,
                                             std::size(regs::median_filter::registers),
                                             STEREOVP_HLS_LAYOUT(regs::median_filter), window * window / 2 + 3);
    if (type == "hamming_correlation") return std::make_unique<HammingBlock>(c);
    if (type == "lr_check") return std::make_unique<LrCheckBlock>(c);
    return nullptr;
}

}  // namespace stereovp
