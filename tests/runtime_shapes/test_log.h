// The tests stand in for the runtime core's glgrade_rt_log and keep what it was told.
#pragma once

#include <string>
#include <vector>

std::vector<std::string>& CapturedLog();
// True if some captured line contains `needle`.
bool LogMentions(const std::string& needle);
