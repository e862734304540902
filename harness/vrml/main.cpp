// glgrade-vrml [--script SCRIPT.json] SCENE.wrl
// glgrade-vrml --serve: a served box's server (common/box_server.h); each request line is
//   vrml {"script": SCRIPT.json, "scene": SCENE.wrl}, rendered in a child of its own.
//
// Run by the host (harness/run) in a sandboxed child, cwd = the submission folder. Everything it
// reports goes out on fd 3 (harness/protocol/channel.h); stderr is only for a person running it
// by hand.
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "common/box_server.h"
#include "common/mesa_cache.h"
#include "common/read_file.h"
#include "player.h"
#include "protocol/channel.h"

namespace {

int usage() {
  std::fprintf(stderr, "usage: glgrade-vrml [--script SCRIPT.json] SCENE.wrl\n");
  return 2;
}

// A bad script or command line is the grader's fault, reported like any other.
int grader_fault(const std::string& message) {
  std::fprintf(stderr, "glgrade-vrml: %s\n", message.c_str());
  glgrade::protocol::send(glgrade::protocol::kResultFd,
                          {{"type", "fault"}, {"who", "grader"}, {"message", message}});
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scene, script_path;
  if (argc == 2 && std::string(argv[1]) == "--serve") {
    const std::string line = glgrade::serve_runs();  // returns in a child, with its request
    const nlohmann::json j = line.rfind("vrml ", 0) == 0
                                 ? nlohmann::json::parse(line.substr(5), nullptr, false)
                                 : nlohmann::json();
    if (!j.is_object()) return grader_fault("the host sent a bad request: " + line);
    scene = j.value("scene", "");
    script_path = j.value("script", "");
    argc = 1;  // nothing more to parse
  }
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--script" && i + 1 < argc) {
      script_path = argv[++i];
    } else if (!a.empty() && a[0] == '-') {
      return usage();
    } else if (scene.empty()) {
      scene = a;
    } else {
      return usage();
    }
  }
  if (scene.empty()) return usage();

  glgrade::vrml::Run run;
  run.scene_path = scene;
  run.fd = glgrade::protocol::kResultFd;
  if (script_path.empty()) {
    run.script = glgrade::script::default_script();
  } else {
    try {
      run.script = glgrade::script::parse_text(
          glgrade::read_file(script_path, glgrade::script::kMaxScriptBytes));
    } catch (const glgrade::FileError& e) {
      return grader_fault(std::string("cannot read the script: ") + e.what());
    } catch (const std::invalid_argument& e) {
      return grader_fault(e.what());
    }
  }
  const int status = glgrade::vrml::play(run);
  glgrade::wait_for_mesa_cache_writes();
  return status;
}
