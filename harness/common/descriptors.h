// The descriptors a process has open, from /proc/self/fd.
#pragma once

#include <vector>

namespace glgrade {

// Descriptors at or above `from` open in this process, ascending (the listing's own not among
// them); none when /proc is not there.
std::vector<int> open_descriptors(int from);

}  // namespace glgrade
