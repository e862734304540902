// Reference renders: the reference solution run over a scenario with the same runtime as the
// submission, kept in a cache keyed by (the reference's files and assets, the scenario's script,
// the runtime build), so grading costs one run of the submission plus the comparisons. A cache
// entry is written to a temporary folder and renamed into place: concurrent graders never see
// half an entry, and the first to finish wins.
#pragma once

#include <string>

#include "harness/grade/pipeline.h"

namespace glgrade::grade {

// $GLGRADE_CACHE, else $XDG_CACHE_HOME/glgrade, else ~/.cache/glgrade.
std::string default_cache_dir();

// A digest of what makes frames: the runner, the runtime library, the wrap list, the VRML
// renderer and the headers students include. Memoised by (path, size, mtime) under cache_dir.
std::string runtime_build_id(const run::Install& install, const std::string& cache_dir);

// The cache key of one scenario of a rubric's reference.
std::string reference_key(const Rubric& rubric, const Scenario& scenario,
                          const std::string& build_id);

// The reference's runs over every scenario, from the cache or made now (fresh = always made
// now, and the cache entry replaced). Throws GraderFault when the reference does not run well.
Runs reference_runs(const Rubric& rubric, const Environment& env, bool fresh = false);

}  // namespace glgrade::grade
