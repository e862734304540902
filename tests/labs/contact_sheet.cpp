#include "contact_sheet.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace glgrade::testing {
namespace {

std::string folder_of(const std::string& title) {
  return title.substr(0, title.find('/'));
}

// Text that fits the cell: the end of it, which tells programs apart, is what is kept.
std::string fit(const std::string& s, int width, double scale) {
  int base = 0;
  std::string t = s;
  while (t.size() > 3 &&
         cv::getTextSize(t, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base).width > width - 4)
    t = ".." + t.substr(3);
  return t;
}

}  // namespace

cv::Mat contact_sheet(const std::vector<Tile>& tiles, const SheetLayout& l) {
  // Cell positions first: a lab starts a new row.
  std::vector<cv::Point> at;
  int col = 0, row = 0;
  for (size_t i = 0; i < tiles.size(); ++i) {
    if (i > 0 && (col == l.columns || folder_of(tiles[i].title) != folder_of(tiles[i - 1].title))) {
      col = 0;
      ++row;
    }
    at.emplace_back(col * l.cell, row * (l.cell + l.label_px));
    ++col;
  }
  const int rows = tiles.empty() ? 0 : row + 1;
  cv::Mat sheet(std::max(1, rows * (l.cell + l.label_px)), l.columns * l.cell, CV_8UC3,
                cv::Scalar(96, 96, 96));
  const double scale = 0.36;
  for (size_t i = 0; i < tiles.size(); ++i) {
    const cv::Rect cell(at[i].x, at[i].y, l.cell, l.cell);
    const cv::Mat& img = tiles[i].image;
    if (img.empty()) {
      cv::line(sheet, cell.tl(), cell.br(), cv::Scalar(0, 0, 255), 2);
      cv::line(sheet, {cell.x, cell.y + l.cell}, {cell.x + l.cell, cell.y}, cv::Scalar(0, 0, 255),
               2);
    } else {
      const double f = std::min(static_cast<double>(l.cell - 4) / img.cols,
                                static_cast<double>(l.cell - 4) / img.rows);
      cv::Mat small;
      cv::resize(img, small, cv::Size(), f, f, f < 1 ? cv::INTER_AREA : cv::INTER_NEAREST);
      const cv::Rect dst(cell.x + (l.cell - small.cols) / 2, cell.y + (l.cell - small.rows) / 2,
                         small.cols, small.rows);
      small.copyTo(sheet(dst));
    }
    const int text_y = cell.y + l.cell + 11;
    cv::putText(sheet, fit(tiles[i].title, l.cell, scale), {cell.x + 2, text_y},
                cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    cv::putText(sheet, fit(tiles[i].caption, l.cell, scale), {cell.x + 2, text_y + 13},
                cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(160, 255, 255), 1, cv::LINE_AA);
  }
  return sheet;
}

}  // namespace glgrade::testing
