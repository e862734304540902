// The event script: what a person would do in front of the program's window, on a virtual clock.
// Parsed once at the boundary (host side, to reject bad scripts with a message naming the step;
// and again in the runner from the host's normalised copy). Format: docs/script.md.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace glgrade::script {

enum class Button { left, middle, right };

struct Capture {
  std::string name;
  std::optional<double> at_ms;  // what the window showed at that virtual time
};
struct Key {
  int code = 0;      // aux key code (AUX_LEFT = 0x25, 'a' = 97 ...)
  std::string name;  // as written in the script
  int repeat = 1;
};
struct Mouse {
  bool down = true;  // "down" or "up"
  Button button = Button::left;
  int x = 0, y = 0;  // window pixels, y down
};
struct Drag {
  Button button = Button::left;
  int from_x = 0, from_y = 0, to_x = 0, to_y = 0;
  int steps = 8;  // intermediate moves between down and up
};
struct Idle {
  int calls = 1;
};
struct Wait {
  double ms = 0;
};
struct Resize {
  int width = 0, height = 0;
};
// Lets virtual time pass until the program is back in its event loop (a display() that loops
// with Sleep has returned), for at most max_ms of virtual time.
struct Settle {
  double max_ms = 60000;
};

using Step = std::variant<Capture, Key, Mouse, Drag, Idle, Wait, Resize, Settle>;

struct Script {
  std::optional<int> window_width, window_height;  // forces the window size
  double idle_tick_ms = 10;                        // virtual time one idle call takes at least
  std::vector<Step> steps;
};

// Bounds of a script (docs/script.md), checked by parse(): what the host can write and the
// results channel can carry, and what a run can afford within its time limit, so that a script
// beyond them is refused as bad input instead of ending as the student's fault.
inline constexpr size_t kMaxScriptBytes = 1 << 20;  // the whole text
inline constexpr size_t kMaxStringBytes = 1024;     // any string in it
inline constexpr size_t kMaxCaptureNameBytes = 64;  // NAME.png must fit any file system
inline constexpr size_t kMaxSteps = 10000;
inline constexpr size_t kMaxCaptures = 256;  // = run::ResultLimits::max_frames
inline constexpr double kMaxEvents = 20000;  // events(): what the program is asked to handle
// Each resize costs the runner about 1 MiB that it keeps (a new framebuffer): a few hundred
// would end in memory_limit, blamed on the student. Labs resize once or twice.
inline constexpr size_t kMaxResizes = 64;

// Throws std::invalid_argument with a message naming the step ("step 3 (key): unknown key
// \"LEFTT\"...").
Script parse(const nlohmann::json& j);
Script parse_text(const std::string& text);
// The script used when none is given: one capture, "initial", after the first display.
Script default_script();
nlohmann::json to_json(const Script& s);

// The events a script asks the program to handle, at most: key presses, mouse events (a drag's
// down, moves and up), resizes, idle calls, and the idle calls waiting may cost (the virtual
// time waited, by wait_ms steps or until the last at_ms capture, over idle_tick_ms).
double events(const Script& s);

// Aux key code for a script key name, or -1.
int key_code(const std::string& name);
int button_mask(Button b);  // AUX_LEFTBUTTON ...
const char* button_name(Button b);

}  // namespace glgrade::script
