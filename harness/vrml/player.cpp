#include "player.h"

#include <unistd.h>

#include <type_traits>
#include <variant>

#include "gl_context.h"
#include "protocol/channel.h"
#include "scene.h"

namespace glgrade::vrml {
namespace {

using nlohmann::json;

class Reporter {
 public:
  explicit Reporter(int fd) : fd_(fd) {}
  void send(const json& header, const void* payload = nullptr, size_t bytes = 0) {
    // Nobody is left to report to; the run is over either way (the runner does the same).
    if (!protocol::send(fd_, header, payload, bytes)) _exit(125);
  }
  void log(const std::string& message, double virtual_ms) {
    send({{"type", "log"}, {"message", message}, {"virtual_ms", virtual_ms}});
  }
  void flush_coin_warnings(double virtual_ms) {
    for (const std::string& w : Scene::take_warnings()) log("Coin: " + w, virtual_ms);
  }

 private:
  int fd_;
};

std::string base_name(const std::string& path) {
  size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

int play(const Run& run) {
  Reporter out(run.fd);
  Scene::init_coin();

  Scene scene;
  LoadError error;
  if (!scene.load(run.scene_path, &error)) {
    json fault = {{"type", "fault"}, {"who", "program"}, {"message", error.message}};
    if (error.line > 0) fault["line"] = error.line;
    out.send(fault);
    return 1;
  }

  int width = run.script.window_width.value_or(kDefaultWidth);
  int height = run.script.window_height.value_or(kDefaultHeight);
  OffscreenGL gl;
  std::string gl_error;
  if (!gl.open(width, height, &gl_error)) {
    out.send({{"type", "fault"}, {"who", "grader"}, {"message", gl_error}});
    return 2;
  }
  // A browser window: single-buffered as far as the grader can tell, RGB, 24-bit depth
  // (raw = AUX_SINGLE | AUX_RGB | AUX_DEPTH24, in the GLAUX runner's terms).
  out.send({{"type", "window"},
            {"title", base_name(run.scene_path)},
            {"width", width},
            {"height", height},
            {"display_mode",
             {{"raw", 32},
              {"double", false},
              {"rgb", true},
              {"alpha", false},
              {"depth", true},
              {"depth_bits", 24},
              {"stencil", false},
              {"accum", false}}}});

  double now = 0;
  long frames = 0;
  bool told_about_input = false;
  scene.set_time_ms(now);
  out.flush_coin_warnings(now);

  auto capture = [&](const script::Capture& c) {
    if (c.at_ms) {
      if (*c.at_ms >= now) {
        now = *c.at_ms;
      } else {
        out.log("capture \"" + c.name + "\" asks for " + std::to_string(*c.at_ms) +
                    " ms, earlier than now; a VRML scene cannot be shown in the past, so it is "
                    "captured as it is now",
                now);
      }
    }
    scene.set_time_ms(now);
    scene.render(gl.width(), gl.height());
    std::vector<uint8_t> pixels = gl.read_top_down();
    ++frames;
    out.flush_coin_warnings(now);
    out.send({{"type", "frame"},
              {"name", c.name},
              {"width", gl.width()},
              {"height", gl.height()},
              {"virtual_ms", now},
              {"frame", frames},
              {"state", scene.state()},
              {"trace", scene.summary()}},
             pixels.data(), pixels.size());
  };
  auto ignore_input = [&](const char* what) {
    if (told_about_input) return;
    told_about_input = true;
    out.log(std::string(what) +
                " steps are accepted but do nothing: the VRML renderer has no navigation, every "
                "frame is drawn from the file's Viewpoint (or the framing camera)",
            now);
  };

  for (const script::Step& step : run.script.steps) {
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, script::Capture>) {
            capture(s);
          } else if constexpr (std::is_same_v<T, script::Resize>) {
            if (!gl.resize(s.width, s.height)) {
              out.send({{"type", "fault"},
                        {"who", "grader"},
                        {"message", "cannot resize the window to " + std::to_string(s.width) + "x" +
                                        std::to_string(s.height)}});
              _exit(2);
            }
          } else if constexpr (std::is_same_v<T, script::Wait>) {
            now += s.ms;
          } else if constexpr (std::is_same_v<T, script::Idle>) {
            now += s.calls * run.script.idle_tick_ms;
          } else if constexpr (std::is_same_v<T, script::Settle>) {
            // A scene has no event loop to come back to: nothing to wait for.
          } else if constexpr (std::is_same_v<T, script::Key>) {
            ignore_input("key");
          } else {
            ignore_input("mouse");
          }
        },
        step);
  }
  out.send({{"type", "script_done"}, {"virtual_ms", now}, {"frames_presented", frames}});
  out.send({{"type", "end"},
            {"virtual_ms", now},
            {"frames_presented", frames},
            {"trace", scene.summary()}});
  return 0;
}

}  // namespace glgrade::vrml
