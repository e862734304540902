// CIELab (D65) from 8-bit sRGB and the CIEDE2000 colour difference (Sharma, Wu, Dalal 2005).
#pragma once

#include <cstdint>

namespace glgrade::compare {

struct Lab {
  double L = 0, a = 0, b = 0;
};

Lab srgb8_to_lab(uint8_t r, uint8_t g, uint8_t b);
double ciede2000(const Lab& x, const Lab& y);

}  // namespace glgrade::compare
