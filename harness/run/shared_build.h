// One gcc build for all the scenarios of a grade. A scenario changes only the script and the
// run's limits, which a build never sees: the same files make the same shared object, so the
// first scenario's is kept (its bytes, read by the host without following anything the build
// left) and placed in the next scenarios' build folders instead of building again. A C++ hand-in
// of a lab with three scenarios paid three gcc builds (~175 ms each in a deadline burst).
// Kept per grade (grade::run_scenarios), never between submissions.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace glgrade::run {

struct SharedBuild {
  std::string so;          // the shared object's bytes; empty until a build succeeded
  nlohmann::json compile;  // that build's run.json "compile"
};

// After a gcc build that succeeded: keeps `work`/build/student.so and the run.json "compile" of
// it. A build folder the host cannot read as one regular file (a link, too big) keeps nothing:
// the next scenario builds again.
void keep_build(SharedBuild& shared, const std::string& work, const nlohmann::json& compile);

// Writes the kept shared object into `work`/build/student.so (a new file, never through a link);
// the run.json "compile" for it, or nullopt when it could not be placed (then build).
std::optional<nlohmann::json> place_build(const SharedBuild& shared, const std::string& work);

}  // namespace glgrade::run
