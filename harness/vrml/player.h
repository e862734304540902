// Plays an event script against a VRML scene and reports over the results channel with the same
// messages, in the same order, as the GLAUX runner: window, frame*, script_done, end.
#pragma once

#include <string>

#include "script/script.h"

namespace glgrade::vrml {

struct Run {
  std::string scene_path;  // as given on the command line, relative to the submission folder
  script::Script script;   // script::default_script() when none was given
  int fd = 3;              // protocol::kResultFd
};

// Returns the process exit code: 0 after "end", 1 after a "fault" from the student's file, 2
// after a "fault" that is the grader's (no GL context). Exits with 125 if the host went away.
int play(const Run& run);

// The default window when the script does not set one.
inline constexpr int kDefaultWidth = 400;
inline constexpr int kDefaultHeight = 400;

}  // namespace glgrade::vrml
