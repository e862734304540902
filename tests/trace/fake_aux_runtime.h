#pragma once
#include <GL/glaux.h>

#include <string>

namespace glgrade::trace::testing {
extern std::string g_aux_last;       // name of the last fake aux function reached
extern double g_aux_arg;             // its first numeric argument, where it has one
extern AUX_RGBImageRec g_aux_image;  // what the fake image loaders return
}  // namespace glgrade::trace::testing
