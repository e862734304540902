// Runs small synthetic lab programs through the real run stage (build + runner) and reads back
// the frames they showed, for pixel probes.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "build/compile.h"
#include "run/run.h"

namespace glgrade::testing {

// A fresh folder under the system's temporary one (glgrade-NAME-XXXXXX), removed at destruction.
struct ScratchDir {
  explicit ScratchDir(const std::string& name);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string path;
};

// A scratch folder that the slots may search, holding a shader database folder
// (run::shader_db_folder): `db`, or "" with `why`.
struct ShaderDbDir : ScratchDir {
  explicit ShaderDbDir(const std::string& name);
  std::string db, why;
};

// A file's bytes ("" when it cannot be read).
std::string read_bytes(const std::string& path);

struct Png {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
  // Pixel at (x, y), y down, as {r, g, b}.
  std::array<int, 3> at(int x, int y) const;
  // Bounding box {x0, y0, x1, y1} of pixels of this colour (within tol), or all -1.
  std::array<int, 4> bbox(std::array<int, 3> colour, int tol = 8) const;
  long count(std::array<int, 3> colour, int tol = 8) const;
};

struct RunOut {
  nlohmann::json run;  // run.json
  std::map<std::string, Png> frames;
  std::string out_dir;  // removed after the run unless GLGRADE_KEEP_TEST_OUT is set
};

struct Program {
  std::map<std::string, std::string> files;  // name -> content
  nlohmann::json script;                     // null: no script
  bool sandboxed = false;
  build::Compiler compiler = build::Compiler::automatic;
  run::RunnerPool* pool = nullptr;
  sandbox::ShaderCache shader_cache;
  double wall_seconds = 0;  // the run's wall limit; 0: StepLimits' own
};

RunOut run(const Program& p);

// A 24-bit BMP file of w x h texels: `rows` are the file's rows as stored, bottom row first,
// each padded to 4 bytes, B G R per texel.
std::string bmp24(int w, int h, const std::string& rows);

// patrat.c drawing a red square from (50, 50) to (150, 150) on black.
std::string red_square_program();

// The patrat.c skeleton of lab 2 with a body to fill in.
std::string aux_program(const std::string& globals, const std::string& display,
                        const std::string& main_setup, const char* mode = "AUX_SINGLE | AUX_RGB");

}  // namespace glgrade::testing
