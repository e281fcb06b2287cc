#include "tools/calibrate.h"

#include "platform/image_format.h"
#include "tools/read_image.h"
#include "tools/cli_number.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace stereovp::calibrate {

using tools::parse_number;

namespace {

std::vector<cv::Point3f> board_points(const Board& b) {
  std::vector<cv::Point3f> pts;
  for (int y = 0; y < b.corners.height; ++y)
    for (int x = 0; x < b.corners.width; ++x) pts.emplace_back(float(x * b.square), float(y * b.square), 0.f);
  return pts;
}

bool find_corners(const cv::Mat& img, const Board& b, std::vector<cv::Point2f>& out) {
  if (!cv::findChessboardCorners(img, b.corners, out, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
    return false;
  // A 15x15 refinement window: OpenCV's sample's 23x23 reaches past the
  // board's outer corners on some of opencv-doc's pairs and pulls them by pixels.
  cv::cornerSubPix(img, out, cv::Size(7, 7), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01));
  return true;
}

void copy(const cv::Mat& m, double* dst, int n) {
  cv::Mat d;
  m.convertTo(d, CV_64F);
  const double* src = d.ptr<double>();
  for (int i = 0; i < n; ++i) dst[i] = i < int(d.total()) ? src[i] : 0.0;
}

cv::Size parse_board(const std::string& v, const std::string& opt = "--board") {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(v.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 2 || h < 2)
    throw std::invalid_argument(opt + ": '" + v + "' is not " +
                                (opt == "--board" ? "COLSxROWS of inner corners, e.g. 9x6" : "WIDTHxHEIGHT"));
  return {w, h};
}

cv::Mat read_grey(const std::string& path) {
  const cv::Mat m = tools::read_image(path, cv::IMREAD_GRAYSCALE);
  if (m.empty())
    throw std::invalid_argument(path + ": cannot read it as an image (expected a " +
                                std::string(kDecodableImageFormats) + " file)");
  return m;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> read_image_list(const std::string& xml) {
  cv::FileStorage fs;
  try {
    fs.open(xml, cv::FileStorage::READ);
  } catch (const cv::Exception&) {
  }
  if (!fs.isOpened()) throw std::invalid_argument(xml + ": cannot read it as an OpenCV image list");
  const cv::FileNode list = fs.getFirstTopLevelNode();
  if (list.type() != cv::FileNode::SEQ || list.size() % 2 != 0 || list.size() == 0)
    throw std::invalid_argument(xml + ": expected a list of image files, left and right alternating");
  const std::string dir = xml.find('/') == std::string::npos ? "" : xml.substr(0, xml.rfind('/') + 1);
  std::vector<std::pair<std::string, std::string>> pairs;
  for (std::size_t i = 0; i + 1 < list.size(); i += 2)
    pairs.emplace_back(dir + std::string(list[int(i)]), dir + std::string(list[int(i + 1)]));
  return pairs;
}

StereoCalibration calibrate(const std::vector<std::pair<cv::Mat, cv::Mat>>& pairs, const Board& board, double alpha) {
  StereoCalibration c;
  std::vector<std::vector<cv::Point3f>> objects;
  for (const auto& [l, r] : pairs) {
    if (c.image.area() == 0) c.image = l.size();
    if (l.size() != c.image || r.size() != c.image)
      throw std::invalid_argument("every image must have the size of the first, " + std::to_string(c.image.width) +
                                  "x" + std::to_string(c.image.height));
    std::vector<cv::Point2f> cl, cr;
    if (!find_corners(l, board, cl) || !find_corners(r, board, cr)) continue;
    c.corners[0].push_back(cl);
    c.corners[1].push_back(cr);
    objects.push_back(board_points(board));
  }
  c.pairs = int(objects.size());
  if (c.pairs < 3)
    throw std::invalid_argument("the board was found in both views of " + std::to_string(c.pairs) +
                                " pairs; calibration needs at least 3");
  for (int s = 0; s < 2; ++s) {
    std::vector<cv::Mat> rv, tv;
    cv::calibrateCamera(objects, c.corners[s], c.image, c.k[s], c.dist[s], rv, tv);
  }
  c.rms = cv::stereoCalibrate(objects, c.corners[0], c.corners[1], c.k[0], c.dist[0], c.k[1], c.dist[1], c.image, c.R,
                              c.T, c.E, c.F, cv::CALIB_FIX_INTRINSIC);
  cv::stereoRectify(c.k[0], c.dist[0], c.k[1], c.dist[1], c.image, c.R, c.T, c.rect[0], c.rect[1], c.proj[0],
                    c.proj[1], c.Q, cv::CALIB_ZERO_DISPARITY, alpha);
  return c;
}

stereo_calib_t calibration_block(const StereoCalibration& c) {
  stereo_calib_t b{};
  b.magic = STEREO_CALIB_MAGIC;
  b.version = STEREO_CALIB_VERSION;
  b.width = uint32_t(c.image.width);
  b.height = uint32_t(c.image.height);
  b.dist_coeffs = uint32_t(std::min<std::size_t>(c.dist[0].total(), 8));
  for (int s = 0; s < 2; ++s) {
    copy(c.k[s], b.camera[s].k, 9);
    copy(c.dist[s], b.camera[s].dist, 8);
    copy(c.rect[s], b.camera[s].r, 9);
    copy(c.proj[s], b.camera[s].p, 12);
  }
  copy(c.Q, b.q, 16);
  return b;
}

stereo_calib_t identity_block(int width, int height) {
  stereo_calib_t b{};
  b.magic = STEREO_CALIB_MAGIC;
  b.version = STEREO_CALIB_VERSION;
  b.width = uint32_t(width);
  b.height = uint32_t(height);
  b.dist_coeffs = 5;
  for (auto& cam : b.camera) {
    for (int i = 0; i < 3; ++i) cam.k[4 * i] = cam.r[4 * i] = cam.p[5 * i] = 1.0;
  }
  for (int i = 0; i < 4; ++i) b.q[5 * i] = 1.0;
  return b;
}

RowError row_error(const std::vector<std::vector<cv::Point2f>>& left, const std::vector<std::vector<cv::Point2f>>& right) {
  std::vector<double> e;
  for (std::size_t i = 0; i < left.size() && i < right.size(); ++i)
    for (std::size_t j = 0; j < left[i].size() && j < right[i].size(); ++j) e.push_back(std::abs(left[i][j].y - right[i][j].y));
  RowError r;
  if (e.empty()) return r;
  std::sort(e.begin(), e.end());
  double sum = 0;
  for (double v : e) sum += v;
  r.corners = long(e.size());
  r.mean = sum / double(e.size());
  r.p95 = e[std::min(e.size() - 1, std::size_t(0.95 * double(e.size())))];
  r.max = e.back();
  r.within_half = double(std::upper_bound(e.begin(), e.end(), 0.5) - e.begin()) / double(e.size());
  return r;
}

RowError row_error(const StereoCalibration& c) {
  std::vector<std::vector<cv::Point2f>> rect[2];
  for (int s = 0; s < 2; ++s)
    for (const auto& corners : c.corners[s]) {
      rect[s].emplace_back();
      cv::undistortPoints(corners, rect[s].back(), c.k[s], c.dist[s], c.rect[s], c.proj[s]);
    }
  return row_error(rect[0], rect[1]);
}

int remap_window_rows(const StereoCalibration& c) {
  double shift = 0;
  for (int s = 0; s < 2; ++s) {
    cv::Mat mx, my;
    cv::initUndistortRectifyMap(c.k[s], c.dist[s], c.rect[s], c.proj[s], c.image, CV_32FC1, mx, my);
    for (int y = 0; y < my.rows; ++y)
      for (int x = 0; x < my.cols; ++x) {
        const float v = my.at<float>(y, x), u = mx.at<float>(y, x);
        if (u >= 0 && v >= 0 && u <= c.image.width - 1 && v <= c.image.height - 1)
          shift = std::max(shift, double(std::abs(v - float(y))));
      }
  }
  return 2 * int(std::ceil(shift)) + 2;
}

namespace {

void write_storage(const StereoCalibration& c, const std::string& path) {
  cv::FileStorage fs(path, cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw std::invalid_argument("--out " + path + ": cannot write it");
  fs << "image_width" << c.image.width << "image_height" << c.image.height << "pairs" << c.pairs << "rms" << c.rms;
  fs << "M1" << c.k[0] << "D1" << c.dist[0] << "M2" << c.k[1] << "D2" << c.dist[1];
  fs << "R" << c.R << "T" << c.T << "E" << c.E << "F" << c.F;
  fs << "R1" << c.rect[0] << "R2" << c.rect[1] << "P1" << c.proj[0] << "P2" << c.proj[1] << "Q" << c.Q;
}

void write_block(const stereo_calib_t& b, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out || !out.write(reinterpret_cast<const char*>(&b), sizeof b))
    throw std::invalid_argument("--params " + path + ": cannot write it");
}

int write_identity(cv::Size size, const std::string& params) {
  if (params.empty()) throw std::invalid_argument("--identity needs --params FILE.bin");
  write_block(identity_block(size.width, size.height), params);
  std::printf("calibrate: identity calibration block for %dx%d written to %s\n", size.width, size.height,
              params.c_str());
  return 0;
}

int check_rows(const std::pair<std::string, std::string>& files, const Board& board) {
  const cv::Mat l = read_grey(files.first), r = read_grey(files.second);
  std::vector<cv::Point2f> cl, cr;
  if (!find_corners(l, board, cl) || !find_corners(r, board, cr))
    throw std::invalid_argument("the " + std::to_string(board.corners.width) + "x" +
                                std::to_string(board.corners.height) + " board is not in both images");
  const RowError e = row_error({cl}, {cr});
  std::printf("calibrate: rows of %ld matched corners: |y_left - y_right| mean %.3f px, 95%% %.3f px, max %.3f px, "
              "%.1f%% within 0.5 px\n",
              e.corners, e.mean, e.p95, e.max, 100 * e.within_half);
  return 0;
}

}  // namespace

int run_calibrate_cli(const std::vector<std::string>& args) {
  try {
    std::vector<std::pair<std::string, std::string>> files;
    Board board;
    double alpha = 0;
    std::string out, params;
    cv::Size identity;
    std::pair<std::string, std::string> check;
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      const std::size_t need = a == "--pair" || a == "--check-rows" ? 2 : 1;
      if (i + need >= args.size()) throw std::invalid_argument(a + ": missing value");
      if (a == "--list") {
        const auto list = read_image_list(args[++i]);
        files.insert(files.end(), list.begin(), list.end());
      } else if (a == "--pair") {
        files.emplace_back(args[i + 1], args[i + 2]);
        i += 2;
      } else if (a == "--board") {
        board.corners = parse_board(args[++i]);
      } else if (a == "--square") {
        board.square = parse_number(a, args[++i]);
      } else if (a == "--alpha") {
        alpha = parse_number(a, args[++i]);
      } else if (a == "--out") {
        out = args[++i];
      } else if (a == "--params") {
        params = args[++i];
      } else if (a == "--identity") {
        identity = parse_board(args[++i], "--identity");
      } else if (a == "--check-rows") {
        check = {args[i + 1], args[i + 2]};
        i += 2;
      } else {
        throw std::invalid_argument("unknown option '" + a + "'");
      }
    }
    if (identity.area() > 0) return write_identity(identity, params);
    if (!check.first.empty()) return check_rows(check, board);
    if (files.empty())
      throw std::invalid_argument("usage: calibrate --list XML | --pair LEFT RIGHT ... [--board WxH] [--square S] "
                                  "[--alpha A] [--out FILE.yml] [--params FILE.bin]; calibrate --identity WxH "
                                  "--params FILE.bin; calibrate --check-rows LEFT RIGHT [--board WxH]");
    std::vector<std::pair<cv::Mat, cv::Mat>> images;
    for (const auto& [l, r] : files) {
      cv::Mat left = read_grey(l);  // the left first: the message names the first bad file
      images.emplace_back(std::move(left), read_grey(r));
    }
    const StereoCalibration c = calibrate(images, board, alpha);
    if (!out.empty()) write_storage(c, out);
    if (!params.empty()) write_block(calibration_block(c), params);
    const RowError e = row_error(c);
    std::printf("calibrate: %d of %zu pairs show the %dx%d board in both views; %dx%d, RMS %.3f px\n", c.pairs,
                files.size(), board.corners.width, board.corners.height, c.image.width, c.image.height, c.rms);
    std::printf("calibrate: rectified corners: |y_left - y_right| mean %.3f px, 95%% %.3f px, max %.3f px, %.1f%% within "
                "0.5 px; remap needs win_rows >= %d\n",
                e.mean, e.p95, e.max, 100 * e.within_half, remap_window_rows(c));
    return 0;
  } catch (const std::invalid_argument& e) {
    std::cerr << "calibrate: error: " << e.what() << "\n";
    return 2;
  } catch (const cv::Exception& e) {
    std::cerr << "calibrate: error: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace stereovp::calibrate
