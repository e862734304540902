#include "fixtures.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>

namespace glgrade::grade::testing {
namespace fs = std::filesystem;

RubricDir::RubricDir() {
  std::string templ = (fs::temp_directory_path() / "grade-test-XXXXXX").string();
  root_ = ::mkdtemp(templ.data());
  std::ofstream(root_ + "/ref.c") << "int main(void) { return 0; }\n";
}

RubricDir::~RubricDir() {
  std::error_code ec;
  fs::remove_all(root_, ec);
}

std::string RubricDir::write(const std::string& id, const std::string& text) const {
  const fs::path p = fs::path(root_) / (id + ".json");
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p.string();
}

Rubric RubricDir::load(const std::string& id, const std::string& text) const {
  return load_rubric(write(id, text), id + ".json");
}

std::string rubric_json(const std::string& id, const std::string& captures,
                        const std::string& criteria, double points) {
  std::string steps;
  std::size_t start = 0;
  while (start <= captures.size()) {
    const std::size_t comma = captures.find(',', start);
    const std::string name = captures.substr(start, comma == std::string::npos ? comma : comma - start);
    steps += (steps.empty() ? "" : ", ") + std::string("{\"capture\": \"") + name + "\"}";
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  const std::string lab = id.substr(3, 2);
  return R"({"id": ")" + id + R"(", "lab": )" + std::to_string(std::stoi(lab)) + R"(,
    "title": {"ro": "Titlu", "en": "Title"},
    "statement": {"ro": "Enunț", "en": "Statement"},
    "reference": "../ref.c",
    "scenarios": [{"id": "main", "script": {"steps": [)" + steps + R"(]}}],
    "points": )" + nlohmann::json(points).dump() + R"(,
    "criteria": )" + criteria + "}";
}

cv::Mat frame_with_rect(cv::Size size, cv::Rect r, cv::Scalar rgb) {
  cv::Mat m(size, CV_8UC4, cv::Scalar(255, 255, 255, 255));
  cv::rectangle(m, r, cv::Scalar(rgb[0], rgb[1], rgb[2], 255), cv::FILLED);
  return m;
}

nlohmann::json finished_run(const nlohmann::json& captures, const nlohmann::json& trace) {
  return {{"verdict", "ok"},
          {"outcome", "finished"},
          {"captures", captures},
          {"trace", trace},
          {"window", {{"display_mode", {{"depth", false}, {"double", false}}}}},
          {"compile", {{"ok", true}, {"diagnostics", ""}}}};
}

StandInGrade::StandInGrade()
    : rubric(dir.load("lab02/app1", rubric_json("lab02/app1", "initial", R"([{"id": "runs",
        "kind": "runs", "points": 1, "title": {"ro": "a", "en": "b"}}])", 1))),
      submission(dir.root() + "/patrat.c") {
  std::ofstream(submission) << "int main(void) { return 0; }\n";
  env.cache_dir = dir.root() + "/cache";
}

Graded StandInGrade::grade() {
  return grade_submission(rubric, {submission}, dir.root() + "/out", Lang::en, env);
}

}  // namespace glgrade::grade::testing
