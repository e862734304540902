// The HTTP API under /api/v1 (docs/api.md). One class holds what the handlers share; its
// routes are registered by topic from sibling files: api_auth.cpp (log in, accounts, courses),
// api_submissions.cpp (submit, status, grade, files), api_instructor.cpp (class table, exports,
// re-grade, deadlines, roster), api_rubrics.cpp (upload, check, publish).
#pragma once

#include <httplib.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "catalog.h"
#include "config.h"
#include "http.h"
#include "metrics.h"
#include "queue_pace.h"
#include "store.h"

namespace glgrade::server {

class SlowClientGuard;  // slow_clients.h

// The authenticated caller of a request.
struct Caller {
  User user;
  std::string token_hash;
  std::vector<Membership> courses;
  bool admin() const { return user.role == "admin"; }
  // "student", "instructor", or "" when not in the course (admins: "instructor").
  std::string role_in(const std::string& course) const;
};

class Api {
 public:
  Api(const Config& config, Store& store, Catalog& catalog, Metrics& metrics,
      std::function<void()> on_enqueue);
  void install(httplib::Server& server);
  void set_guard(SlowClientGuard* g) { guard_ = g; }

  using Handler = std::function<void(const httplib::Request&, httplib::Response&)>;
  using AuthHandler =
      std::function<void(const Caller&, const httplib::Request&, httplib::Response&)>;

 private:
  // Wraps a handler: errors become JSON, and (auth) the token is checked and rate-limited.
  Handler open(Handler h);
  Handler authed(AuthHandler h);
  Caller authenticate(const httplib::Request& req);

  void install_auth(httplib::Server& s);
  void install_submissions(httplib::Server& s);
  void install_instructor(httplib::Server& s);
  void install_rubrics(httplib::Server& s);

  // 404 unless the caller may see the course; 403 unless instructor (when `staff`).
  void require_course(const Caller& c, const std::string& course, bool staff);
  // The assignment of a course the caller may see (404 otherwise).
  Assignment require_assignment(const Caller& c, const std::string& course, const std::string& id,
                                bool staff);
  // A submission the caller may see: their own, or (staff) one of a course they teach; 404.
  Submission require_submission(const Caller& c, int64_t id);

  json assignment_json(const Caller& c, const Assignment& a, bool details);
  json submission_json(const Submission& s, bool links);
  // The status a page polls: the submission, and while it waits its place in the queue.
  json status_json(const Submission& s);
  int64_t submit(const Caller& c, const httplib::Request& req, json* answer);

  const Config& config_;
  Store& store_;
  Catalog& catalog_;
  Metrics& metrics_;
  std::function<void()> on_enqueue_;
  RateLimiter per_token_, per_student_submit_, per_login_;
  Pace pace_;
  SlowClientGuard* guard_ = nullptr;
};

// Regex pieces of the routes: a course id, an assignment id (labNN/NAME), a number.
inline const std::string kCourse = "([a-z0-9][a-z0-9_-]{0,31})";
inline const std::string kAssignment = "(lab[0-9]{2}/[A-Za-z0-9_][A-Za-z0-9._-]{0,63})";
inline const std::string kId = "([0-9]{1,18})";

}  // namespace glgrade::server
