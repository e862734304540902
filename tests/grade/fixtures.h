// Small synthetic inputs for the grading tests: rubrics written to a temporary folder, frames
// drawn with OpenCV, run.json objects as the host writes them.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>

#include "harness/grade/grade.h"
#include "harness/grade/pipeline.h"
#include "harness/grade/rubric.h"

namespace glgrade::grade::testing {

// A temporary folder with a reference solution file (ref.c), removed at destruction.
class RubricDir {
 public:
  RubricDir();
  ~RubricDir();
  // Writes labNN/NAME.json (NAME with its folder, e.g. "lab07/app3") and returns its path.
  std::string write(const std::string& id, const std::string& text) const;
  // Writes then parses it.
  Rubric load(const std::string& id, const std::string& text) const;
  const std::string& root() const { return root_; }

 private:
  std::string root_;
};

// A minimal valid rubric's JSON with one scenario capturing `captures` (comma separated) and the
// given criteria array (JSON text); points = the criteria's sum.
std::string rubric_json(const std::string& id, const std::string& captures,
                        const std::string& criteria, double points);

// A white frame with a filled rectangle of `rgb` (RGBA8).
cv::Mat frame_with_rect(cv::Size size, cv::Rect r, cv::Scalar rgb = {255, 0, 0});

// run.json of a run that finished well, with these captures (each with `state` and `trace`).
nlohmann::json finished_run(const nlohmann::json& captures = nlohmann::json::array(),
                            const nlohmann::json& trace = nlohmann::json::object());

// The whole grade of a submission with env.run_program standing in for the runs (the
// reference's first, then the submission's): lab02/app1 with one scenario capturing `initial`
// and a runs criterion, a patrat.c, the reference cache in the folder.
struct StandInGrade {
  RubricDir dir;
  Rubric rubric;
  std::string submission;
  Environment env;
  StandInGrade();
  Graded grade();  // into dir/out, in English
};

}  // namespace glgrade::grade::testing
