#include "harness/compare/image_io.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>

namespace glgrade::compare {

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
