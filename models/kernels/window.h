// Shared machinery of the k x k window blocks (mean, census, median).
//
// Every window block is written once as a *row kernel*: a callable
//   void(const TIn* const* rows, TOut* out)
// that receives the k input rows of one output row (top to bottom, already
// clamped vertically) and writes one output row, clamping horizontally itself.
// The frame form and the line-streaming form only differ in where the k row
// pointers come from, so they cannot disagree.
//
// Border rule of the window blocks: by default replicate the edge pixel
// (coordinates clamped to the image), i.e. OpenCV's BORDER_REPLICATE. A
// line-buffer RTL gets this by re-reading its first line at the top, holding
// the last line at the bottom, and holding the edge pixel of its shift
// register at the left and right ends. A block may instead reflect rows
// without repeating the edge (BORDER_REFLECT_101: row -1 is row 1), as OpenCV's
// StereoBM prefilter does, or read zero rows outside the image (a constant
// border, as XfOpenCV's census does); the horizontal rule stays the row
// kernel's own.
#pragma once

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/kernels/image.h"

namespace stereovp::kernels {

namespace detail {

inline int clamp_index(int i, int n) { return i < 0 ? 0 : (i >= n ? n - 1 : i); }

/// Which input row stands for row i of an n-row image at the top and bottom.
enum class VerticalBorder { replicate, reflect101, zero };

/// The input row standing for row i, or -1 for a row of zeros.
inline int border_index(int i, int n, VerticalBorder border) {
  if (border == VerticalBorder::zero) return i < 0 || i >= n ? -1 : i;
  if (border == VerticalBorder::reflect101 && n > 1) {
    if (i < 0) i = -i;
    if (i >= n) i = 2 * (n - 1) - i;
  }
  return clamp_index(i, n);
}

/// Checks a window size: odd and within [lo, hi]; the message names the block.
inline void check_window(const char* block, int k, int lo, int hi) {
  if (k % 2 == 0 || k < lo || k > hi) {
    throw std::invalid_argument(std::string(block) + ": window size " + std::to_string(k) +
                                " must be odd and in " + std::to_string(lo) + ".." +
                                std::to_string(hi));
  }
}

inline void check_width(const char* block, int width) {
  if (width < 1) {
    throw std::invalid_argument(std::string(block) + ": line width " + std::to_string(width) +
                                " must be at least 1");
  }
}

/// Copies a row into dst[0 .. width+2r) with r replicated edge pixels each side.
template <typename T>
void pad_row(const T* src, int width, int r, T* dst) {
  std::fill(dst, dst + r, src[0]);
  std::memcpy(dst + r, src, sizeof(T) * static_cast<std::size_t>(width));
  std::fill(dst + r + width, dst + 2 * r + width, src[width - 1]);
}

/// Frame form: runs a row kernel over a whole image with clamped rows.
template <typename TIn, typename TOut, typename RowKernel>
void run_window_frame(const Image<TIn>& in, int k, RowKernel& kernel, Image<TOut>& out,
                      VerticalBorder border = VerticalBorder::replicate) {
  const int r = k / 2;
  out.resize(in.width, in.height);
  std::vector<const TIn*> rows(static_cast<std::size_t>(k));
  const std::vector<TIn> zeros(static_cast<std::size_t>(in.width), TIn{});
  for (int y = 0; y < in.height; ++y) {
    for (int i = 0; i < k; ++i) {
      const int src = border_index(y - r + i, in.height, border);
      rows[i] = src < 0 ? zeros.data() : in.row(src);
    }
    kernel(rows.data(), out.row(y));
  }
}

/// Line-streaming form: holds the last k-1 input lines (the block's line
/// buffers); line n completes output line n - r. flush() emits the last r lines
/// with the bottom line replicated, then re-arms for the next frame.
template <typename TIn, typename TOut>
class WindowLineStream {
 public:
  WindowLineStream(int k, int width, VerticalBorder border = VerticalBorder::replicate)
      : k_(k), r_(k / 2), width_(width), border_(border),
        ring_(static_cast<std::size_t>(k - 1) * width), out_(static_cast<std::size_t>(width)),
        zeros_(static_cast<std::size_t>(width), TIn{}), rows_(static_cast<std::size_t>(k)) {}

  template <typename RowKernel>
  const TOut* push(const TIn* line, RowKernel& kernel) {
    const int n = rows_in_;
    const TOut* result = nullptr;
    if (n >= r_) {
      const int y = n - r_;
      // Rows above the image: replicated row 0, reflected rows that are
      // already in (reflecting row -j gives row j <= r = n - y), or zeros.
      for (int i = 0; i < k_; ++i) {
        const int src = border_index(y - r_ + i, n + 1, border_);
        rows_[i] = src < 0 ? zeros_.data() : src == n ? line : slot(src);
      }
      kernel(rows_.data(), out_.data());
      ++rows_out_;
      result = out_.data();
    }
    if (k_ > 1) std::memcpy(slot(n), line, sizeof(TIn) * static_cast<std::size_t>(width_));
    ++rows_in_;
    return result;
  }

  template <typename RowKernel>
  const TOut* flush(RowKernel& kernel) {
    if (rows_out_ >= rows_in_) {
      reset();
      return nullptr;
    }
    const int y = rows_out_;
    for (int i = 0; i < k_; ++i) {
      const int src = border_index(y - r_ + i, rows_in_, border_);
      rows_[i] = src < 0 ? zeros_.data() : slot(src);
    }
    kernel(rows_.data(), out_.data());
    ++rows_out_;
    return out_.data();
  }

  void reset() { rows_in_ = rows_out_ = 0; }
  int rows_in() const { return rows_in_; }
  int rows_out() const { return rows_out_; }
  int width() const { return width_; }

 private:
  TIn* slot(int n) { return ring_.data() + static_cast<std::size_t>(n % (k_ - 1)) * width_; }

  int k_, r_, width_;
  VerticalBorder border_;
  std::vector<TIn> ring_;
  std::vector<TOut> out_;
  std::vector<TIn> zeros_;
  std::vector<const TIn*> rows_;
  int rows_in_ = 0;
  int rows_out_ = 0;
};

}  // namespace detail

/// @brief Line-streaming form of a k x k window block, built from its row
/// kernel: push() input lines top to bottom; each returns the output line it
/// completes (nullptr while the k-1 line buffers fill). After the last line
/// call flush() until it returns nullptr; the stream is then ready for the
/// next frame. Returned pointers stay valid until the next call.
template <typename RowKernel, typename Params, typename TIn, typename TOut,
          detail::VerticalBorder Border = detail::VerticalBorder::replicate>
class WindowFilterStream {
 public:
  WindowFilterStream(const Params& p, int width, detail::VerticalBorder border = Border)
      : size_(p.size), kernel_(p, width), stream_(p.size, width, border) {}
  const TOut* push(const TIn* line) { return stream_.push(line, kernel_); }
  const TOut* flush() { return stream_.flush(kernel_); }
  void reset() { stream_.reset(); }
  int line_buffers() const { return size_ - 1; }
  int rows_in() const { return stream_.rows_in(); }
  int rows_out() const { return stream_.rows_out(); }

 private:
  int size_;
  RowKernel kernel_;
  detail::WindowLineStream<TIn, TOut> stream_;
};

}  // namespace stereovp::kernels
