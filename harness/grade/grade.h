// Grading: a pure function from a rubric and the runs' results (the submission's and the
// reference's run.json and frames, per scenario) to a score, feedback in both languages, the
// figures each decision used, and evidence images. No files, no processes: the CLI, the server
// and `glgrade check` call it on runs they made (pipeline.h) or tests build by hand.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "harness/grade/rubric.h"
#include "harness/grade/text.h"

namespace glgrade::grade {

// One scenario's run: run.json and the frames it captured (RGBA8, by capture name).
struct ScenarioRun {
  nlohmann::json run;
  std::map<std::string, cv::Mat> frames;
  std::map<std::string, std::string> frame_files;  // the PNG each frame was read from, if any
};

// The runs of a program over a rubric's scenarios, in the rubric's order.
struct Runs {
  std::vector<ScenarioRun> scenarios;
};

enum class Status { passed, partial, failed, not_run };
const char* to_string(Status s);

// An image to keep beside the grade: written by output.h as `<criterion>_<role>.png`.
struct EvidenceImage {
  std::string role;  // reference, submission, diff, strip, frame, from, to
  cv::Mat image;     // RGBA8; empty when `file` holds it already
  std::string file;  // a PNG that holds it (copied, not encoded again)
};

struct CriterionResult {
  std::string id;
  std::string kind;
  Text title;
  double points = 0, max_points = 0;
  Status status = Status::not_run;
  Text feedback;
  nlohmann::json figures = nlohmann::json::object();
  std::vector<EvidenceImage> evidence;
};

struct GradeResult {
  std::string assignment;
  std::string rubric_version;
  double score = 0, max_score = 0;
  // The submission's run verdict: ok, compile_error, runtime_error, time_limit, ... (the worst of
  // its scenarios); internal_error means no grade could be given (the grader's fault).
  std::string verdict = "ok";
  Text verdict_text;  // what happened to the program, in words (empty when it ran well)
  std::vector<CriterionResult> criteria;
  std::vector<std::pair<std::string, Text>> notes;  // pitfalls the trace proves
  std::string diagnostics;                          // the compiler's, with the student's names
};

struct GradeOptions {
  // Images are only made for criteria that lost points, and for every image criterion its
  // reference/submission pair (with the difference picture and the strip unless the two are
  // identical), unless this is set.
  bool all_evidence = false;
  // Care masks of image criteria, loaded by the caller: criterion id -> mask image.
  std::map<std::string, cv::Mat> masks;
};

// Grades `submission` against `reference` (both run over rubric.scenarios). A submission whose
// runs did not all finish well gets its runs criterion's verdict and 0 (not_run) elsewhere.
GradeResult grade(const Rubric& rubric, const Runs& submission, const Runs& reference,
                  const GradeOptions& options = {});

// The verdict of one run.json, in words for a student (empty for ok).
Text verdict_text(const nlohmann::json& run);

}  // namespace glgrade::grade
