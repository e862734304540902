// Writing evidence images to disk (libpng, image_io.h).
#pragma once

#include <map>
#include <string>

#include "harness/compare/compare.h"

namespace glgrade::compare {

// Writes the non-empty evidence images as PNG into dir (created if needed); returns
// name -> path for "diff", "flip", "side_by_side", "error_mask".
std::map<std::string, std::string> write_evidence(const std::string& dir, const Evidence& e);

}  // namespace glgrade::compare
