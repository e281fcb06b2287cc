// Shared input of the ADSW kernel tests: pre-processed records of a crop of
// both Aloe views at 385x333 (x0.3, the accuracy benchmark's size).
#pragma once

#include "models/kernels/adsw_preprocess.h"
#include "tests/models/kernels/kernel_test_util.h"

namespace stereovp::kernels::test {

struct AloeRecords {
  RecordImage left, right;  ///< empty when opencv-doc's Aloe is missing
};

inline AloeRecords aloe_records(const cv::Rect& crop) {
  AloeRecords out;
  const cv::Mat l = load_aloe("aloeL.jpg"), r = load_aloe("aloeR.jpg");
  if (l.empty() || r.empty()) return out;
  cv::Mat ls, rs;
  cv::resize(l, ls, cv::Size(385, 333), 0, 0, cv::INTER_AREA);
  cv::resize(r, rs, cv::Size(385, 333), 0, 0, cv::INTER_AREA);
  out.left = adsw_preprocess(from_mat(ls(crop).clone()), {});
  out.right = adsw_preprocess(from_mat(rs(crop).clone()), {});
  return out;
}

}  // namespace stereovp::kernels::test
