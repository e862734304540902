#include "api.h"

#include <cmath>

#include "auth.h"
#include "harness/grade/pipeline.h"
#include "slow_clients.h"

namespace glgrade::server {

std::string Caller::role_in(const std::string& course) const {
  for (const Membership& m : courses)
    if (m.course == course) return admin() ? "instructor" : m.role;
  return admin() ? "instructor" : "";
}

Api::Api(const Config& config, Store& store, Catalog& catalog, Metrics& metrics,
         std::function<void()> on_enqueue)
    : config_(config),
      store_(store),
      catalog_(catalog),
      metrics_(metrics),
      on_enqueue_(std::move(on_enqueue)),
      per_token_(config.requests_per_second, config.request_burst),
      per_student_submit_(1.0 / std::max(0.001, config.submit_every_seconds), config.submit_burst),
      per_login_(10.0 / 60, 10),
      pace_(store) {}

Api::Handler Api::open(Handler h) {
  return [this, h = std::move(h)](const httplib::Request& req, httplib::Response& res) {
    if (guard_) guard_->handling(req.remote_addr, req.remote_port);
    try {
      h(req, res);
    } catch (const ApiError& e) {
      send_error(res, e);
    } catch (const DbError& e) {
      std::fprintf(stderr, "glgrade serve: database: %s\n", e.what());
      send_error(res, ApiError{503, "the database does not answer; try again"});
    } catch (const std::exception& e) {
      std::fprintf(stderr, "glgrade serve: %s %s: %s\n", req.method.c_str(), req.path.c_str(),
                   e.what());
      send_error(res, ApiError{500, "internal error (the grader's fault, not yours)"});
    }
  };
}

Api::Handler Api::authed(AuthHandler h) {
  return open([this, h = std::move(h)](const httplib::Request& req, httplib::Response& res) {
    const Caller c = authenticate(req);
    h(c, req, res);
  });
}

Caller Api::authenticate(const httplib::Request& req) {
  const std::string header = req.get_header_value("Authorization");
  const std::string prefix = "Bearer ";
  if (header.size() <= prefix.size() || header.compare(0, prefix.size(), prefix) != 0)
    fail(401, "log in first: send Authorization: Bearer TOKEN (POST /api/v1/login)");
  const std::string token = header.substr(prefix.size());
  const std::string hash = auth::token_hash(token);
  int retry = 0;
  if (!per_token_.take(hash, &retry))
    throw ApiError{429, "too many requests; slow down", json::object(), retry};
  const std::optional<User> u = store_.user_of_token(hash, now_ms());
  if (!u) fail(401, "the token is unknown, expired or revoked: log in again");
  Caller c;
  c.user = *u;
  c.token_hash = hash;
  c.courses = store_.memberships(u->id);
  return c;
}

void Api::require_course(const Caller& c, const std::string& course, bool staff) {
  const std::string role = c.role_in(course);
  if (role.empty() || (c.admin() && !store_.course_exists(course))) fail(404, "no such course");
  if (staff && role != "instructor") fail(403, "only the course's instructors may do this");
}

Assignment Api::require_assignment(const Caller& c, const std::string& course,
                                   const std::string& id, bool staff) {
  require_course(c, course, staff);
  const std::optional<Assignment> a = store_.assignment(course, id);
  if (!a) fail(404, "no such assignment in " + course);
  return *a;
}

Submission Api::require_submission(const Caller& c, int64_t id) {
  std::optional<Submission> s = store_.submission(id);
  // Another student's submission, or one of a course the instructor does not teach, is the
  // same 404 as one that does not exist.
  if (!s || (s->user_id != c.user.id && c.role_in(s->course) != "instructor"))
    fail(404, "no such submission");
  return *s;
}

json Api::assignment_json(const Caller& c, const Assignment& a, bool details) {
  RubricPtr r;
  try {
    r = catalog_.rubric(a);
  } catch (const std::exception& e) {
    return {{"course", a.course}, {"id", a.id}, {"error", e.what()}};
  }
  json j = {{"course", a.course},
            {"id", a.id},
            {"lab", r->lab},
            {"title", {{"ro", r->title.ro}, {"en", r->title.en}}},
            {"points", r->points},
            {"kind", r->kind},
            {"files", r->expected_files},
            {"max_files", std::min<int>(r->max_files, static_cast<int>(config_.uploads.max_files))},
            {"policy", r->policy},
            {"deadline_at", time_or_null(a.deadline_ms)},
            {"deadline_ms", a.deadline_ms ? json(*a.deadline_ms) : json(nullptr)},
            {"rubric_version", a.version},
            {"source", a.source}};
  if (details) {
    j["statement"] = {{"ro", r->statement.ro}, {"en", r->statement.en}};
    json crit = json::array();
    for (const auto& k : r->criteria)
      crit.push_back({{"id", k.id},
                      {"kind", k.kind()},
                      {"points", k.points},
                      {"title", {{"ro", k.title.ro}, {"en", k.title.en}}}});
    j["criteria"] = crit;
  }
  SubmissionFilter f;
  f.user_id = c.user.id;
  f.course = a.course;
  f.assignment = a.id;
  const std::vector<Submission> mine = store_.submissions(f);
  json best = nullptr, last = nullptr;
  for (const Submission& s : mine) {  // newest first
    if (last.is_null())
      last = {{"id", s.id},
              {"score", s.score ? json(*s.score) : json(nullptr)},
              {"status", s.status},
              {"late", s.late}};
    if (s.score && (best.is_null() || *s.score > best["score"].get<double>()))
      best = {{"id", s.id}, {"score", *s.score}};
  }
  j["mine"] = {{"submissions", mine.size()}, {"best", best}, {"last", last}};
  return j;
}

json Api::submission_json(const Submission& s, bool links) {
  json files = json::array();
  for (const auto& [name, bytes] : s.files) files.push_back({{"name", name}, {"bytes", bytes}});
  auto opt = [](const auto& o) { return o ? json(*o) : json(nullptr); };
  json j = {{"id", s.id},
            {"course", s.course},
            {"assignment", s.assignment},
            {"user", s.username},
            {"display_name", s.display_name},
            {"created_at", iso8601(s.created_ms)},
            {"created_ms", s.created_ms},
            {"late", s.late},
            {"status", s.status},
            {"stage", s.stage},
            {"attempts", s.attempts},
            {"score", opt(s.score)},
            {"max_score", opt(s.max_score)},
            {"verdict", s.verdict.empty() ? json(nullptr) : json(s.verdict)},
            {"rubric_version", s.rubric_version.empty() ? json(nullptr) : json(s.rubric_version)},
            {"graded_at", time_or_null(s.graded_ms)},
            {"error", s.error.empty() ? json(nullptr) : json(s.error)}};
  if (!s.files.empty()) j["files"] = files;
  if (links) {
    const std::string base = "/api/v1/submissions/" + std::to_string(s.id);
    j["links"] = {{"self", base},
                  {"grade", base + "/grade"},
                  {"feedback", base + "/feedback?lang=ro"},
                  {"gradescope", base + "/gradescope"}};
  }
  return j;
}

json Api::status_json(const Submission& s) {
  json j = submission_json(s, true);
  std::optional<double> eta_s;
  if (s.status == "queued") {
    // Null when its job is already being claimed, or a regrade has not made one yet.
    const std::optional<int64_t> ahead = store_.jobs_ahead(s.id);
    const std::optional<double> rate = pace_.jobs_per_second();
    if (ahead && rate) eta_s = std::round((*ahead + 1) / *rate);
    j["queue"] = {{"ahead", ahead ? json(*ahead) : json(nullptr)},
                  {"eta_s", eta_s ? json(*eta_s) : json(nullptr)},
                  {"jobs_per_minute", rate ? json(std::round(*rate * 600) / 10) : json(nullptr)}};
  }
  if (const int ms = poll_after_ms(s.status, eta_s)) j["poll_after_ms"] = ms;
  return j;
}

void Api::install(httplib::Server& s) {
  install_auth(s);
  install_submissions(s);
  install_instructor(s);
  install_rubrics(s);
}

}  // namespace glgrade::server
