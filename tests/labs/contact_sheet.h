// One image with many captures side by side, each labelled: to look at every reference capture
// by eye in a minute (a capture that does not show what its name says is found that way).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace glgrade::testing {

struct Tile {
  std::string title;    // e.g. "lab09/app4_cone_colormat.c"
  std::string caption;  // e.g. "cone_red"
  cv::Mat image;        // BGR, any size; empty: drawn as a crossed-out cell
};

struct SheetLayout {
  int cell = 200;  // a capture is scaled to fit cell x cell, keeping its aspect
  int columns = 10;
  int label_px = 30;  // room for the two label lines under each capture
};

// Tiles row by row, on a grey background; a new row starts when the title's folder changes
// (lab02, lab03...), so each lab begins at the left edge.
cv::Mat contact_sheet(const std::vector<Tile>& tiles, const SheetLayout& layout = {});

}  // namespace glgrade::testing
