// From files on disk to a grade: validate the submission against the rubric, run it over the
// rubric's scenarios, get the reference renders (cached, references.h), grade (grade.h) and write
// the grade (output.h). The CLI's `glgrade grade`, `glgrade check` and the server's workers all
// come through here; only how a program is run differs (the pool daemon, a worker's own pool).
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/grade/grade.h"
#include "harness/grade/output.h"
#include "harness/grade/rubric.h"
#include "run/run.h"

namespace glgrade::grade {

// The grader could not do its work (the reference does not run, a cache folder cannot be
// written): never the student's fault; the CLI exits 3.
struct GraderFault : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs one program as `glgrade run` does and returns run.json (frames in options.out_dir).
using RunFunction = std::function<nlohmann::json(const run::Options&)>;

struct Environment {
  run::Install install = run::Install::from_build();
  sandbox::Policy policy;
  run::StepLimits limits;
  run::RunnerPool* pool = nullptr;
  RunFunction run_program = [](const run::Options& o) { return run::run(o); };
  std::string cache_dir;  // reference renders (references.h); "" = default_cache_dir()
  // llvmpipe's compiled shaders kept between runs (run::shader_db_folder), "" for none: every
  // run reads them, and the reference runs add to them when references_write_shaders. Only for
  // the installation's own rubrics: whatever a reference writes there, every later run executes.
  std::string shader_db;
  bool references_write_shaders = false;
};

// The shader cache of a run of the submission, or of the reference, in `env`.
sandbox::ShaderCache shader_cache_for(const Environment& env, bool reference);

// What the grade went through, for a progress display: "running", "comparing", "graded".
using Progress = std::function<void(const std::string& stage)>;

// Throws run::InputError when the files cannot be a submission of this assignment (none, too
// many, a compiled program, a scene for a C lab...), saying what to hand in instead.
void check_submission(const Rubric& rubric, const std::vector<std::string>& files);

// run.json and the frames of one run folder; a frame among `pixels` (run::Options::frames) is
// taken from there instead of its PNG, which must be there all the same.
ScenarioRun load_run(const std::string& dir, nlohmann::json run_json,
                     const std::vector<run::Frame>* pixels = nullptr);

// Runs `files` (with the assignment's assets) over every scenario into out_dir/runs/<scenario>/.
// With the reference's runs, each scenario's CPU limit is scenario_cpu_limit of the reference's.
Runs run_scenarios(const Rubric& rubric, const std::vector<std::string>& files,
                   const std::string& out_dir, const Environment& env,
                   const Runs* reference = nullptr);

// The CPU a submission's run of a scenario may use when the reference's run of it took
// `reference_cpu` seconds (its start-up included, as the submission's is): kCpuFactor times as
// much, at least kCpuFloorSeconds, at most `ceiling` (the environment's run limit). A program
// that never ends then holds a worker for seconds, not for the whole ceiling, on every scenario.
inline constexpr double kCpuFactor = 10, kCpuFloorSeconds = 2;
double scenario_cpu_limit(double reference_cpu, double ceiling);

// The options every grade of the rubric uses: its image criteria's care masks, loaded.
GradeOptions grade_options(const Rubric& rubric);

struct Graded {
  GradeResult result;
  nlohmann::ordered_json grade_json;
  nlohmann::json timing;  // ms: runs, references, grading, writing, total
  Runs reference;         // the reference's runs it was compared with (frames and their files)
};

// The whole grade of one submission into out_dir (grade.json, feedback.md, evidence/, runs/,
// timing.json).
// Throws run::InputError (bad input) or GraderFault.
Graded grade_submission(const Rubric& rubric, const std::vector<std::string>& files,
                        const std::string& out_dir, Lang lang, const Environment& env,
                        const Progress& progress = {});

}  // namespace glgrade::grade
