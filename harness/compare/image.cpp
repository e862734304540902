#include "harness/compare/image.h"

#include <opencv2/imgproc.hpp>
#include <vector>

namespace glgrade::compare {

cv::Mat to_rgba8(const cv::Mat& image) {
  if (image.empty()) return {};
  cv::Mat eight;
  switch (image.depth()) {
    case CV_8U:
      eight = image;
      break;
    case CV_16U:
      image.convertTo(eight, CV_8U, 255.0 / 65535.0);
      break;
    case CV_32F:
    case CV_64F:
      image.convertTo(eight, CV_8U, 255.0);
      break;  // saturates outside [0,1]
    default:
      image.convertTo(eight, CV_8U);
      break;
  }
  cv::Mat out;
  switch (eight.channels()) {
    case 1:
      cv::cvtColor(eight, out, cv::COLOR_GRAY2RGBA);
      break;
    case 2: {  // grey + alpha
      std::vector<cv::Mat> ga;
      cv::split(eight, ga);
      cv::merge(std::vector<cv::Mat>{ga[0], ga[0], ga[0], ga[1]}, out);
      break;
    }
    case 3:
      cv::cvtColor(eight, out, cv::COLOR_RGB2RGBA);
      break;
    case 4:
      out = eight.clone();
      break;
    default: {
      std::vector<cv::Mat> planes;
      cv::split(eight, planes);
      planes.resize(4);
      cv::merge(planes, out);
    }
  }
  return out;
}

}  // namespace glgrade::compare
