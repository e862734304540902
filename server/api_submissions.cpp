// Submitting, and what a submission's owner (or its course's instructors) may read of it.
#include <regex>

#include "api.h"
#include "harness/grade/output.h"
#include "harness/grade/pipeline.h"
#include "uploads.h"

namespace glgrade::server {

namespace {
int64_t id_of(const httplib::Request& req, int i = 1) {
  return std::stoll(req.matches[i]);
}

std::string field(const httplib::Request& req, const char* name) {
  if (!req.has_file(name)) return "";
  return req.get_file_value(name).content.substr(0, 200);
}
}  // namespace

int64_t Api::submit(const Caller& c, const httplib::Request& req, json* answer) {
  if (!req.is_multipart_form_data())
    fail(415, "send the files as multipart/form-data (curl -F files=@patrat.c -F assignment=...)");
  const std::string id = field(req, "assignment");
  if (id.empty()) fail(400, "\"assignment\" is missing (an id like lab02/app1)");
  std::string course = field(req, "course");
  if (course.empty()) {
    if (c.courses.size() != 1) fail(400, "\"course\" is missing: you are in several courses");
    course = c.courses[0].course;
  }
  const Assignment a = require_assignment(c, course, id, false);
  const RubricPtr rubric = catalog_.rubric(a);
  std::vector<NamedBytes> files = uploaded_files(req, "files", config_.uploads, Names::students);
  std::vector<std::string> names;
  for (const NamedBytes& f : files) names.push_back(f.name);
  try {
    grade::check_submission(*rubric, names);
  } catch (const run::InputError& e) {
    fail(422, e.what());
  }
  if (c.role_in(course) == "student") {
    int retry = 0;
    if (!per_student_submit_.take(std::to_string(c.user.id), &retry))
      throw ApiError{
          429, "too many submissions; the next is accepted in " + std::to_string(retry) + " s",
          json::object(), retry};
  }
  const int64_t now = now_ms();
  const bool late = a.deadline_ms && now > *a.deadline_ms;
  const int64_t sid =
      store_.create_submission(c.user.id, course, a.id, late, files_digest(files), files);
  if (on_enqueue_) on_enqueue_();
  *answer = {{"id", sid},
             {"status", "queued"},
             {"stage", "queued"},
             {"late", late},
             {"location", "/api/v1/submissions/" + std::to_string(sid)}};
  return sid;
}

void Api::install_submissions(httplib::Server& s) {
  s.Post("/api/v1/submissions",
         authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
           json answer;
           submit(c, req, &answer);
           res.set_header("Location", answer["location"].get<std::string>());
           send_json(res, 202, answer);
         }));

  s.Get("/api/v1/submissions",
        authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
          SubmissionFilter f;
          f.user_id = c.user.id;
          f.course = req.get_param_value("course");
          f.assignment = req.get_param_value("assignment");
          f.with_files = true;  // the history names the files of each
          json out = json::array();
          for (const Submission& sub : store_.submissions(f))
            out.push_back(submission_json(sub, false));
          send_json(res, 200, out);
        }));

  s.Get("/api/v1/submissions/" + kId,
        authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
          const json j = status_json(require_submission(c, id_of(req)));
          if (j.contains("poll_after_ms"))  // GitHub's name for it, in seconds
            res.set_header("X-Poll-Interval",
                           std::to_string((j["poll_after_ms"].get<int>() + 999) / 1000));
          send_json(res, 200, j);
        }));

  s.Get("/api/v1/submissions/" + kId + "/grade",
        authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
          const Submission sub = require_submission(c, id_of(req));
          const auto text = store_.grade_json(sub.id);
          if (!text) fail(409, "not graded yet (status " + sub.status + ")");
          json g = json::parse(*text);
          const std::string base = "/api/v1/submissions/" + std::to_string(sub.id);
          for (json& k : g["criteria"]) {
            json urls = json::object();
            for (json& e : k["evidence"]) {
              e["url"] = base + "/files/" + e.value("file", "");
              urls[e.value("role", "")] = e["url"];
            }
            k["evidence_urls"] = urls;
          }
          const std::vector<std::string> names = store_.output_names(sub.id);
          const std::set<std::string> have(names.begin(), names.end());
          static const std::regex frame(R"(runs/([^/]+)/([^/]+)\.png)");
          static const std::regex record(R"(runs/([^/]+)/run\.json)");
          json frames = json::array(), runs = json::array();
          std::smatch m;
          for (const std::string& n : names) {
            if (std::regex_match(n, m, frame)) {
              const std::string ref = "reference/" + m[1].str() + "/" + m[2].str() + ".png";
              frames.push_back({{"scenario", m[1].str()},
                                {"capture", m[2].str()},
                                {"url", base + "/files/" + n},
                                {"reference_url",
                                 have.count(ref) ? json(base + "/files/" + ref) : json(nullptr)}});
            } else if (std::regex_match(n, m, record)) {
              runs.push_back({{"scenario", m[1].str()}, {"url", base + "/runs/" + m[1].str()}});
            }
          }
          g["frames"] = frames;
          g["runs"] = runs;
          g["submission"] = sub.id;
          g["graded_at"] = time_or_null(sub.graded_ms);
          g["late"] = sub.late;
          send_json(res, 200, g);
        }));

  s.Get("/api/v1/submissions/" + kId +
            R"(/files/((?:evidence|runs|reference)/[A-Za-z0-9._/-]{1,200}\.png))",
        authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
          const Submission sub = require_submission(c, id_of(req));
          const std::string name = req.matches[2];
          if (name.find("..") != std::string::npos) fail(404, "no such file");
          const auto data = store_.output(sub.id, name);
          if (!data) fail(404, "no such file");
          res.set_header("Cache-Control", "private, max-age=300");
          res.set_content(*data, "image/png");
        }));

  s.Get("/api/v1/submissions/" + kId + R"(/runs/([A-Za-z0-9._-]{1,64}))",
        authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
          const Submission sub = require_submission(c, id_of(req));
          const auto data = store_.output(sub.id, "runs/" + req.matches[2].str() + "/run.json");
          if (!data) fail(404, "no such run");
          res.set_content(*data, "application/json; charset=utf-8");
        }));

  s.Get("/api/v1/submissions/" + kId + "/feedback",
        authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
          const Submission sub = require_submission(c, id_of(req));
          std::string lang = req.has_param("lang") ? req.get_param_value("lang") : "ro";
          if (lang != "ro" && lang != "en") fail(400, "lang is ro or en");
          const auto text = store_.grade_json(sub.id);
          if (!text) fail(409, "not graded yet (status " + sub.status + ")");
          res.set_content(
              grade::feedback_markdown(json::parse(*text), grade::lang_from_string(lang)),
              "text/markdown; charset=utf-8");
        }));

  s.Get("/api/v1/submissions/" + kId + "/gradescope",
        authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
          const Submission sub = require_submission(c, id_of(req));
          const auto text = store_.grade_json(sub.id);
          if (!text) fail(409, "not graded yet (status " + sub.status + ")");
          send_json(res, 200, grade::gradescope_results(json::parse(*text), grade::Lang::en));
        }));

  s.Get("/api/v1/submissions/" + kId + R"(/source/([^/]{1,255}))",
        authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
          const Submission sub = require_submission(c, id_of(req));
          const auto data = store_.submission_file(sub.id, req.matches[2]);
          if (!data) fail(404, "no such file");
          res.set_header("Content-Disposition", "attachment");
          res.set_content(*data, "application/octet-stream");
        }));
}

}  // namespace glgrade::server
