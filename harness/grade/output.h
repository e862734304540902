// A grade on disk: DIR/grade.json (both languages, figures, evidence file names), DIR/feedback.md
// for the student, DIR/evidence/*.png, and on request Gradescope's results.json. The JSON is the
// record the server stores; feedback.md and results.json can be made again from it alone.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "harness/grade/grade.h"
#include "harness/grade/rubric.h"

namespace glgrade::grade {

// grade.json of a result: evidence images are named as write_grade() writes them
// ("evidence/<criterion>-<role>.png"). `lang` picks the plain `title`/`feedback` fields; both
// languages are always under `i18n`.
nlohmann::ordered_json to_json(const GradeResult& g, const Rubric& rubric, Lang lang);

// Writes grade.json, feedback.md and the evidence images; returns grade.json.
nlohmann::ordered_json write_grade(const std::string& dir, const GradeResult& g,
                                   const Rubric& rubric, Lang lang);

// The student's feedback page (Markdown) from grade.json, in `lang`.
std::string feedback_markdown(const nlohmann::json& grade_json, Lang lang);

// Gradescope's autograder results.json from grade.json.
nlohmann::ordered_json gradescope_results(const nlohmann::json& grade_json, Lang lang);

}  // namespace glgrade::grade
