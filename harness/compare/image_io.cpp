#include "harness/compare/image_io.h"

#include <OpenImageIO/imageio.h>

#include <opencv2/imgproc.hpp>
#include <vector>

namespace glgrade::compare {

cv::Mat to_rgba8(const cv::Mat& image) {
  if (image.empty()) return {};
  cv::Mat eight;
  switch (image.depth()) {
    case CV_8U: eight = image; break;
    case CV_16U: image.convertTo(eight, CV_8U, 255.0 / 65535.0); break;
    case CV_32F:
    case CV_64F: image.convertTo(eight, CV_8U, 255.0); break;  // saturates outside [0,1]
    default: image.convertTo(eight, CV_8U); break;
  }
  cv::Mat out;
  switch (eight.channels()) {
    case 1: cv::cvtColor(eight, out, cv::COLOR_GRAY2RGBA); break;
    case 2: {  // grey + alpha
      std::vector<cv::Mat> ga;
      cv::split(eight, ga);
      cv::merge(std::vector<cv::Mat>{ga[0], ga[0], ga[0], ga[1]}, out);
      break;
    }
    case 3: cv::cvtColor(eight, out, cv::COLOR_RGB2RGBA); break;
    case 4: out = eight.clone(); break;
    default: {
      std::vector<cv::Mat> planes;
      cv::split(eight, planes);
      planes.resize(4);
      cv::merge(planes, out);
    }
  }
  return out;
}

cv::Mat load_rgba8(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw ImageError("cannot read image '" + path + "': " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
    throw ImageError("image '" + path + "' has no pixels");
  }
  const int channels = std::min(spec.nchannels, 4);
  cv::Mat raw(spec.height, spec.width, CV_8UC(channels));
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, raw.data)) {
    throw ImageError("cannot decode image '" + path + "': " + in->geterror());
  }
  in->close();
  // A 2-channel file whose second channel is not alpha is still treated as grey+alpha: PNG
  // has no other 2-channel layout.
  return to_rgba8(raw);
}

void save_png(const std::string& path, const cv::Mat& image) {
  CV_Assert(image.depth() == CV_8U && (image.channels() == 3 || image.channels() == 4));
  cv::Mat contiguous = image.isContinuous() ? image : image.clone();
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw ImageError("cannot create '" + path + "': " + OIIO::geterror());
  OIIO::ImageSpec spec(image.cols, image.rows, image.channels(), OIIO::TypeDesc::UINT8);
  if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::UINT8, contiguous.data) ||
      !out->close()) {
    throw ImageError("cannot write '" + path + "': " + out->geterror());
  }
}

}  // namespace glgrade::compare
