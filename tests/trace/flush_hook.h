#pragma once
#include <vector>

namespace glgrade::trace::testing {
// One entry per glgrade_rt_on_flush call: its is_finish argument.
extern std::vector<int> g_flushes;
}  // namespace glgrade::trace::testing
