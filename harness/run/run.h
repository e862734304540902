// One program under one script: build it, run it in the sandbox, keep the frames it showed.
// Writes OUT/NAME.png per capture and OUT/run.json (format: docs/run-json.md). The verdict and
// run.json are the host's: the program only ever reports through the results channel.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "build/compile.h"
#include "image_file.h"
#include "sandbox/sandbox.h"
#include "script/script.h"

namespace glgrade::run {

// Where glgrade's own parts are on the host.
struct Install {
  std::string runtime_dir;      // glgrade-runner, libglgrade_runtime.so, wrap.rsp, pch/
  std::string include_dir;      // the headers students include
  std::string vrml_renderer;    // glgrade-vrml
  static Install from_build();  // the build tree this binary belongs to (or $GLGRADE_INSTALL_*)
};

class RunnerPool;    // pool.h
struct SharedBuild;  // shared_build.h
struct Frame;        // results.h

struct StepLimits {
  sandbox::Limits compile, run;
  StepLimits();
};

struct Options {
  std::vector<std::string> files;  // the submission: sources, headers, assets (.bmp, .wrl...)
  script::Script script = script::default_script();
  bool script_given = false;
  std::string out_dir = "out";
  sandbox::Policy policy;
  StepLimits limits;
  // automatic: tcc for C when it can (build/compile.h), gcc otherwise and when tcc refuses;
  // gcc / tcc: that compiler only (tcc on C++ is bad input).
  build::Compiler compiler = build::Compiler::automatic;
  // Runners started ahead of time (pool.h), or null: each run starts its own.
  RunnerPool* pool = nullptr;
  Install install = Install::from_build();
  // llvmpipe's compiled shaders kept between runs (sandbox::ShaderCache; shader_db.h): off by
  // default. A pooled runner is taken only when its own is the same.
  sandbox::ShaderCache shader_cache;
  // The gcc build of the grade's first scenario, for the others (shared_build.h), or null.
  SharedBuild* shared_build = nullptr;
  // Given, it gets the captured frames' pixels as they were written to out_dir (a run of a
  // program; a scene's are not kept): the grade compares them without decoding its own PNGs.
  std::vector<Frame>* frames = nullptr;
  // PNGs of frames already on disk (a grade's: the reference's frames of the same scenario): a
  // capture with the same pixels is linked from there instead of encoded (image_file.h).
  const KnownPngs* known_pngs = nullptr;
};

// Bad input (a missing file, a forbidden name): nothing was run.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs and writes the files; returns run.json. Throws InputError for bad input. Grader faults
// are reported in run.json as verdict "internal_error", never thrown.
nlohmann::json run(const Options& options);

}  // namespace glgrade::run
