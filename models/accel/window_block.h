// The k x k window blocks over one pixel stream (mean, census, median, x-Sobel):
// a StreamBlock that runs a kernel's line-streaming form line by line.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "models/accel/stream_block.h"

namespace stereovp {

/// @brief One input stream in, one output stream out, through kernel line
/// stream `Stream` (push() per input line, flush() after the last; see
/// models/kernels/window.h). M is the generated catalog model of the type,
/// KParams the kernel's parameters, Out the output pixel type.
template <typename M, typename Stream, typename KParams, typename Out>
class WindowBlock : public StreamBlock {
public:
    using Model = M;

    WindowBlock(const std::string& name, const typename M::Params& p, const KParams& kernel)
        : StreamBlock(name.c_str(), hls_block_spec<M>(p)), kernel_(kernel) {
        kernel_.validate();
    }

protected:
    /// Kernel parameters latched at ap_start (a block with runtime registers overrides).
    KParams& kernel_params() { return kernel_; }

private:
    // A new stream per frame: parameters latched at ap_start reach the kernel.
    void begin_frame(int width, int) override { stream_.emplace(kernel_, width); }
    void process_line(const std::vector<const uint8_t*>& in) override {
        if (const Out* out = stream_->push(in[0])) produce(0, out);
    }
    void end_frame() override {
        while (const Out* out = stream_->flush()) produce(0, out);
    }

    KParams kernel_;
    std::optional<Stream> stream_;
};

/// @brief A WindowBlock whose kernel's only parameter is its window side
/// (`size`), taken from the catalog parameter `window`.
template <typename M, typename Stream, typename KParams, typename Out>
class SizedWindowBlock : public WindowBlock<M, Stream, KParams, Out> {
public:
    SizedWindowBlock(const std::string& name, const typename M::Params& p)
        : WindowBlock<M, Stream, KParams, Out>(name, p, kernel_params(p)) {}

private:
    static KParams kernel_params(const typename M::Params& p) {
        KParams k;
        k.size = p.window;
        return k;
    }
};

}  // namespace stereovp
