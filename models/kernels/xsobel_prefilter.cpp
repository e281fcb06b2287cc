#include "models/kernels/xsobel_prefilter.h"

#include <stdexcept>
#include <string>

namespace stereovp::kernels {

void XSobelParams::validate() const {
  if (size != 3) throw std::invalid_argument("x-Sobel prefilter: the window is 3x3, not " + std::to_string(size));
  if (pre_filter_cap < 1 || pre_filter_cap > 63)
    throw std::invalid_argument("x-Sobel prefilter: pre_filter_cap " + std::to_string(pre_filter_cap) +
                                " must be in 1..63");
}

XSobelRowKernel::XSobelRowKernel(const XSobelParams& p, int width)
    : cap_((p.validate(), detail::check_width("x-Sobel prefilter", width), p.pre_filter_cap)), width_(width) {}

void XSobelRowKernel::operator()(const std::uint8_t* const* rows, std::uint8_t* out) const {
  const std::uint8_t* __restrict r0 = rows[0];
  const std::uint8_t* __restrict r1 = rows[1];
  const std::uint8_t* __restrict r2 = rows[2];
  const int cap = cap_;
  for (int x = 1; x < width_ - 1; ++x) {
    int d = (r0[x + 1] - r0[x - 1]) + 2 * (r1[x + 1] - r1[x - 1]) + (r2[x + 1] - r2[x - 1]);
    d = d < -cap ? -cap : (d > cap ? cap : d);
    out[x] = static_cast<std::uint8_t>(d + cap);
  }
  out[0] = out[width_ - 1] = static_cast<std::uint8_t>(cap);
}

Image8 xsobel_prefilter(const Image8& in, const XSobelParams& p) {
  XSobelRowKernel kernel(p, in.width);
  Image8 out;
  detail::run_window_frame(in, p.size, kernel, out, detail::VerticalBorder::reflect101);
  auto cap_row = [&](int y) { std::fill(out.row(y), out.row(y) + in.width, p.pre_filter_cap); };
  if (p.rows == XSobelParams::Rows::xf) {
    cap_row(0);
    cap_row(in.height - 1);
  } else if (in.height % 2 == 1) {
    cap_row(in.height - 1);
  }
  return out;
}

XSobelStream::XSobelStream(const XSobelParams& p, int width)
    : stream_(p, width), rule_(p.rows),
      edge_row_(static_cast<std::size_t>(width), static_cast<std::uint8_t>(p.pre_filter_cap)) {}

const std::uint8_t* XSobelStream::edge_rows(const std::uint8_t* line, bool last) const {
  if (!line) return line;
  if (rule_ == XSobelParams::Rows::xf) return stream_.rows_out() == 1 || last ? edge_row_.data() : line;
  return last && stream_.rows_in() % 2 == 1 ? edge_row_.data() : line;
}

const std::uint8_t* XSobelStream::push(const std::uint8_t* line) { return edge_rows(stream_.push(line), false); }

const std::uint8_t* XSobelStream::flush() {
  const std::uint8_t* line = stream_.flush();
  return edge_rows(line, line && stream_.rows_out() == stream_.rows_in());
}

}  // namespace stereovp::kernels
