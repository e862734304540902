// Result -> JSON (for the CLI and the grader's feedback) and one-line summaries in English and
// Romanian, the two languages the grader shows feedback in.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "harness/compare/compare.h"

namespace glgrade::compare {

enum class Language { kEnglish, kRomanian };

std::string summary(const Result& r, Language lang);
std::string describe(const Finding& f, Language lang);

// evidence: name -> path, as returned by write_evidence; omitted from the JSON when empty.
nlohmann::ordered_json to_json(const Result& r,
                               const std::map<std::string, std::string>& evidence = {});

}  // namespace glgrade::compare
