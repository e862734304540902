// `glgrade check`: is an assignment ready to grade students? Its reference builds and runs every
// scenario to the end, gets full marks from its own rubric, draws the same frames on two runs,
// and those equal the golden hashes kept beside the rubric; every correct variant gets full
// marks and every buggy one loses exactly the criteria it names. `glgrade bless` rewrites the
// golden hashes after a person has looked at the frames.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "harness/grade/pipeline.h"
#include "harness/grade/rubric.h"

namespace glgrade::grade {

// scenario -> capture -> sha256 of the frame's RGBA pixels.
using Golden = std::map<std::string, std::map<std::string, std::string>>;

std::string golden_path(const Rubric& r);  // rubrics/lab02/app1.golden.json beside app1.json
std::optional<Golden> load_golden(const Rubric& r);  // throws RubricError if it is malformed
void save_golden(const Rubric& r, const Golden& g);
Golden golden_of(const Rubric& r, const Runs& runs);

struct CheckReport {
  std::string id;
  std::vector<std::string> problems;  // empty: ready
  int variants = 0;
  double seconds = 0;
  bool ok() const { return problems.empty(); }
};

// `work_dir`: where the second reference run and the variants' grades are written.
CheckReport check_rubric(const Rubric& r, const Environment& env, const std::string& work_dir);

struct BlessReport {
  std::vector<std::string> changes;  // one line per capture that is new, changed or gone
  std::string frames_dir;            // where the blessed frames are, to look at
};

// Runs the reference afresh and writes its golden hashes.
BlessReport bless(const Rubric& r, const Environment& env);

}  // namespace glgrade::grade
