// The PNG path the grader and the CLI share (image_io.h): every colour type read as RGBA8, the
// size cap checked before any pixel memory is taken, evidence written small and exact.
#include "harness/compare/image_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "png_bytes.h"
#include "temp_dir.h"

namespace glgrade::compare {
namespace {

using synth::Bytes;
using synth::Png;

class ImageIo : public TempDirTest {
 protected:
  std::string write(const std::string& name, const Bytes& bytes) const {
    std::ofstream(path(name), std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    return path(name);
  }
  Bytes read(const std::string& name) const {
    std::ifstream in(path(name), std::ios::binary);
    return Bytes(std::istreambuf_iterator<char>(in), {});
  }
  // The message load_rgba8 throws, or "" when it reads the file.
  std::string load_error(const std::string& file) const {
    try {
      load_rgba8(file);
    } catch (const ImageError& e) {
      return e.what();
    }
    return "";
  }
};

cv::Vec4b at(const cv::Mat& m, int x, int y) {
  return m.at<cv::Vec4b>(y, x);
}

TEST_F(ImageIo, RgbaRoundTripsExactlyWithItsAlpha) {
  cv::Mat img(37, 53, CV_8UC4);
  cv::randu(img, 0, 256);
  save_png(path("a.png"), img);
  EXPECT_EQ(read("a.png")[25], 6) << "colour type RGBA";
  const cv::Mat back = load_rgba8(path("a.png"));
  ASSERT_EQ(back.type(), CV_8UC4);
  EXPECT_EQ(cv::norm(img, back, cv::NORM_INF), 0);
}

TEST_F(ImageIo, OpaqueRgbaIsWrittenAsRgbAndReadBackWithFullAlpha) {
  cv::Mat img(20, 30, CV_8UC4);
  cv::randu(img, 0, 256);
  img.reshape(1, int(img.total())).col(3).setTo(255);
  save_png(path("o.png"), img);
  EXPECT_EQ(read("o.png")[25], 2) << "colour type RGB";
  EXPECT_EQ(cv::norm(img, load_rgba8(path("o.png")), cv::NORM_INF), 0);
}

TEST_F(ImageIo, GreyIsWrittenAsGreyAndReadReplicated) {
  cv::Mat mask(9, 11, CV_8U, cv::Scalar(0));
  mask(cv::Rect(2, 3, 4, 5)).setTo(255);
  save_png(path("m.png"), mask);
  EXPECT_EQ(read("m.png")[25], 0) << "colour type grey";
  const cv::Mat back = load_rgba8(path("m.png"));
  EXPECT_EQ(at(back, 3, 4), cv::Vec4b(255, 255, 255, 255));
  EXPECT_EQ(at(back, 0, 0), cv::Vec4b(0, 0, 0, 255));
}

TEST_F(ImageIo, EveryColourTypeReadsAsRgba8) {
  Png grey{2, 1, 8, 0};
  grey.rows = {{10, 200}};
  EXPECT_EQ(at(load_rgba8(write("g.png", grey.bytes())), 1, 0), cv::Vec4b(200, 200, 200, 255));

  Png grey_alpha{1, 1, 8, 4};
  grey_alpha.rows = {{77, 128}};
  EXPECT_EQ(at(load_rgba8(write("ga.png", grey_alpha.bytes())), 0, 0), cv::Vec4b(77, 77, 77, 128));

  Png palette{2, 1, 8, 3};
  palette.plte = {1, 2, 3, 250, 251, 252};
  palette.trns = {0};  // entry 0 transparent, entry 1 opaque
  palette.rows = {{0, 1}};
  const cv::Mat p = load_rgba8(write("p.png", palette.bytes()));
  EXPECT_EQ(at(p, 0, 0), cv::Vec4b(1, 2, 3, 0));
  EXPECT_EQ(at(p, 1, 0), cv::Vec4b(250, 251, 252, 255));

  Png deep{1, 1, 16, 2};  // 16-bit RGB, rounded to the nearest 8-bit level
  deep.rows = {{0xFF, 0xFF, 0x80, 0x80, 0x00, 0x81}};
  EXPECT_EQ(at(load_rgba8(write("d.png", deep.bytes())), 0, 0), cv::Vec4b(255, 128, 1, 255));
}

TEST_F(ImageIo, InterlacedPngReadsLikeAPlainOne) {
  // Adam7 of a 1x2 image: only passes 1 (row 0) and 7 (row 1) hold pixels.
  Png laced{1, 2, 8, 2, 1};
  laced.rows = {{9, 8, 7}, {1, 2, 3}};
  const cv::Mat m = load_rgba8(write("i.png", laced.bytes()));
  EXPECT_EQ(at(m, 0, 0), cv::Vec4b(9, 8, 7, 255));
  EXPECT_EQ(at(m, 0, 1), cv::Vec4b(1, 2, 3, 255));
}

TEST_F(ImageIo, HugeHeaderIsRefusedNamingTheFileBeforeAnyAllocation) {
  Png huge{100000, 100000};  // 40 GB as RGBA8, in a file of a hundred bytes
  const std::string msg = load_error(write("huge.png", huge.bytes()));
  EXPECT_NE(msg.find("huge.png"), std::string::npos) << msg;
  EXPECT_NE(msg.find("100000x100000"), std::string::npos) << msg;
  EXPECT_NE(msg.find(std::to_string(kMaxImageSide)), std::string::npos) << msg;
  EXPECT_EQ(msg.find("allocate"), std::string::npos) << msg;
}

TEST_F(ImageIo, SizeCapHoldsOnBothSidesOfEachLimit) {
  Png widest{kMaxImageSide, 1};
  widest.rows = {Bytes(size_t{kMaxImageSide} * 4, 7)};
  const cv::Mat m = load_rgba8(write("widest.png", widest.bytes()));
  EXPECT_EQ(m.size(), cv::Size(kMaxImageSide, 1));
  EXPECT_NE(load_error(write("wider.png", Png{kMaxImageSide + 1, 1}.bytes())).find("px a side"),
            std::string::npos);
  // Within the pixel cap the header passes and the missing image data is what fails.
  const std::string at_cap = load_error(write("at_cap.png", Png{8192, 4096}.bytes()));
  EXPECT_NE(at_cap.find("cannot decode"), std::string::npos) << at_cap;
  const std::string over = load_error(write("over.png", Png{8193, 4096}.bytes()));
  EXPECT_NE(over.find("8193x4096 pixels, more than"), std::string::npos) << over;
}

TEST_F(ImageIo, NonPngAndTruncatedFilesAreErrorsNamingThePath) {
  EXPECT_NE(load_error(write("x.bmp", {'B', 'M', 0, 0, 0, 0, 0, 0, 0, 0}))
                .find("'" + path("x.bmp") + "' is not a PNG"),
            std::string::npos);
  Png ok{4, 4};
  ok.rows.assign(4, Bytes(16, 99));
  Bytes cut = ok.bytes();
  cut.resize(cut.size() - 30);  // into the IDAT
  const std::string msg = load_error(write("cut.png", cut));
  EXPECT_NE(msg.find("cannot decode image '" + path("cut.png") + "'"), std::string::npos) << msg;
  EXPECT_NE(load_error(path("absent.png")).find("absent.png"), std::string::npos);
}

TEST_F(ImageIo, WritingRefusesWhatPngCannotHold) {
  EXPECT_THROW(save_png(path("f.png"), cv::Mat(2, 2, CV_32FC3)), ImageError);
  EXPECT_THROW(save_png(path("two.png"), cv::Mat(2, 2, CV_8UC2)), ImageError);
  EXPECT_THROW(save_png((dir_ / "no-such-dir" / "x.png").string(), cv::Mat(2, 2, CV_8UC3)),
               ImageError);
}

// The grader reads and writes PNGs in-process, many per grade: an image library that drags
// GDAL/FFmpeg in (OpenImageIO, OpenCV's imgcodecs) would cost every process 0.2-1 s at start.
TEST(ImageIoLinkage, CompareLibraryLoadsNoImageCodecLibrary) {
  std::ifstream maps("/proc/self/maps");
  const std::string text((std::istreambuf_iterator<char>(maps)), {});
  for (const char* lib : {"libOpenImageIO", "libopencv_imgcodecs", "libgdal", "libavcodec"})
    EXPECT_EQ(text.find(lib), std::string::npos) << lib << " is mapped";
}

}  // namespace
}  // namespace glgrade::compare
