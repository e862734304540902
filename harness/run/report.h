// The host's account of one sandboxed run in run.json: verdict, outcome, captures (written as
// PNG files here), window, trace, the program's output. Pure bookkeeping over what the sandbox
// measured and what the results channel carried.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "image_file.h"
#include "results.h"
#include "sandbox/sandbox.h"

namespace glgrade::run {

nlohmann::json step_json(const sandbox::Result& r);

// Adds the run's fields to `j` and writes OUT/NAME.png per capture (keep_png: a frame among
// `known` is linked from there); returns the milliseconds spent writing them.
double report_run(nlohmann::json& j, const sandbox::Result& r, const Results& res,
                  const std::string& out_dir, const KnownPngs* known = nullptr);

}  // namespace glgrade::run
