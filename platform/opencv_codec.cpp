// The OpenCV side of stereovp, built as the module stereovp_opencv.so and
// loaded by platform/opencv_module.cpp only when an image needs it.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <stdexcept>
#include <string>

#include "platform/image_format.h"
#include "platform/opencv_module.h"
#include "tools/calibrate.h"
#include "tools/eval.h"

namespace stereovp {

namespace {

cv::Mat view(const GreyImage& image) {
    return cv::Mat(image.height, image.width, CV_8UC1, const_cast<uint8_t*>(image.pixels.data()));
}

GreyImage copy(const cv::Mat& m) {
    GreyImage out;
    out.width = m.cols;
    out.height = m.rows;
    const cv::Mat c = m.isContinuous() ? m : m.clone();
    out.pixels.assign(c.data, c.data + c.total());
    return out;
}

// OpenCV's own limits (e.g. more pixels than OPENCV_IO_MAX_IMAGE_PIXELS) and
// corrupt data: a message for the user, not an exception type of OpenCV's.
std::runtime_error opencv_error(const std::string& what, const cv::Exception& e) {
    return std::runtime_error(what + " (OpenCV: " + e.err + ")");
}

std::vector<uint8_t> encode(const cv::Mat& m) {
    std::vector<uint8_t> bytes;
    if (!cv::imencode(".png", m, bytes)) throw std::runtime_error("PNG encoding failed");
    return bytes;
}

class OpenCvCodec : public OpenCvModule {
public:
    GreyImage decode_grey(const std::vector<uint8_t>& bytes) override {
        if (!decodable_image_format(bytes.data(), bytes.size()))
            throw std::runtime_error(std::string("not a ") + kDecodableImageFormats + " file");
        cv::Mat img;
        try {
            img = cv::imdecode(bytes, cv::IMREAD_GRAYSCALE);
        } catch (const cv::Exception& e) {
            throw opencv_error("cannot read the file as an image", e);
        }
        if (img.empty()) throw std::runtime_error("cannot read the file as an image");
        return copy(img);
    }
    GreyImage resize(const GreyImage& image, int width, int height) override {
        const bool shrink = width < image.width && height < image.height;
        cv::Mat resized;
        try {
            cv::resize(view(image), resized, cv::Size(width, height), 0, 0, shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
        } catch (const cv::Exception& e) {
            throw opencv_error("cannot resize the image to " + std::to_string(width) + "x" + std::to_string(height), e);
        }
        return copy(resized);
    }
    std::vector<uint8_t> encode_png(const GreyImage& image) override { return encode(view(image)); }
    std::vector<uint8_t> encode_jet_png(const GreyImage& image, int max_value) override {
        const cv::Mat img = view(image);
        double max = max_value;
        if (max == 0) cv::minMaxLoc(img, nullptr, &max);
        cv::Mat scaled, colour;
        img.convertTo(scaled, CV_8U, max > 0 ? 255.0 / max : 1.0);
        cv::applyColorMap(scaled, colour, cv::COLORMAP_JET);
        if (max_value > 0) colour.setTo(cv::Scalar(0, 0, 0), img > max);  // invalid: black
        return encode(colour);
    }
    int eval(const std::vector<std::string>& args) override { return eval::run_eval_cli(args); }
    int calibrate(const std::vector<std::string>& args) override { return calibrate::run_calibrate_cli(args); }
};

}  // namespace

}  // namespace stereovp

extern "C" stereovp::OpenCvModule* stereovp_opencv_module() {
    static stereovp::OpenCvCodec codec;
    return &codec;
}
