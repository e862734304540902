// What a course shows: its assignments (everyone in it), and for its instructors every
// submission, the class table, exports, re-grades, deadlines and the roster.
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "api.h"
#include "auth.h"
#include "harness/grade/output.h"

namespace glgrade::server {

namespace {

struct Counted {
  const Submission* best = nullptr;
  const Submission* last = nullptr;
  int count = 0, pending = 0;
  const Submission* by(const std::string& policy) const { return policy == "last" ? last : best; }
};

// A student's submissions (newest first) by what counts: the best graded one, the last graded.
std::map<int64_t, Counted> count_by_student(const std::vector<Submission>& subs) {
  std::map<int64_t, Counted> out;
  for (const Submission& s : subs) {
    Counted& c = out[s.user_id];
    ++c.count;
    if (!s.score) {
      if (s.status == "queued" || s.status == "running") ++c.pending;
      continue;
    }
    if (!c.last) c.last = &s;
    if (!c.best || *s.score >= *c.best->score) c.best = &s;  // ties: the earlier one
  }
  return out;
}

// Every submission of one assignment, newest first: what its instructors' views all start from.
std::vector<Submission> all_of(Store& store, const Assignment& a) {
  SubmissionFilter f;
  f.course = a.course;
  f.assignment = a.id;
  f.limit = 1000000;
  return store.submissions(f);
}

json brief(const Submission* s) {
  if (!s) return nullptr;
  return {{"id", s->id},
          {"score", *s->score},
          {"late", s->late},
          {"created_at", iso8601(s->created_ms)}};
}

std::string csv_cell(const std::string& v) {
  // A cell an LMS or a spreadsheet reads as text: quoted when needed, and never a formula.
  std::string s = v;
  if (!s.empty() && std::string("=+-@\t\r").find(s[0]) != std::string::npos) s = "'" + s;
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string number(double v) {
  std::ostringstream o;
  o << std::round(v * 100) / 100;
  return o.str();
}

std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool q = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (q) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        out.back() += '"', ++i;
      else if (c == '"')
        q = false;
      else
        out.back() += c;
    } else if (c == '"')
      q = true;
    else if (c == ',')
      out.emplace_back();
    else if (c != '\r')
      out.back() += c;
  }
  for (std::string& f : out) {
    while (!f.empty() && (f.back() == ' ')) f.pop_back();
    while (!f.empty() && f.front() == ' ') f.erase(f.begin());
  }
  return out;
}

}  // namespace

void Api::install_instructor(httplib::Server& s) {
  const std::string A = "/api/v1/courses/" + kCourse + "/assignments/" + kAssignment;

  s.Get("/api/v1/assignments",
        authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
          const std::string only = req.get_param_value("course");
          json out = json::array();
          for (const Membership& m : c.courses) {
            if (!only.empty() && m.course != only) continue;
            for (const Assignment& a : store_.assignments(m.course))
              out.push_back(assignment_json(c, a, false));
          }
          send_json(res, 200, out);
        }));

  s.Get(A, authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
          const Assignment a = require_assignment(c, req.matches[1], req.matches[2], false);
          send_json(res, 200, assignment_json(c, a, true));
        }));

  s.Get(A + "/submissions",
        authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
          const Assignment a = require_assignment(c, req.matches[1], req.matches[2], true);
          json out = json::array();
          for (const Submission& sub : all_of(store_, a))
            out.push_back(submission_json(sub, false));
          send_json(res, 200, out);
        }));

  s.Get("/api/v1/courses/" + kCourse + R"(/students/([A-Za-z0-9._@-]{1,64})/submissions)",
        authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
          const std::string course = req.matches[1];
          require_course(c, course, true);
          const auto u = store_.user_by_name(req.matches[2]);
          if (!u) fail(404, "no such student in " + course);
          SubmissionFilter f;
          f.user_id = u->id;
          f.course = course;
          json out = json::array();
          for (const Submission& sub : store_.submissions(f))
            out.push_back(submission_json(sub, false));
          send_json(res, 200, out);
        }));

  s.Get(A + "/table",
        authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
          const Assignment a = require_assignment(c, req.matches[1], req.matches[2], true);
          const RubricPtr r = catalog_.rubric(a);
          const std::vector<Submission> subs = all_of(store_, a);
          const auto counted = count_by_student(subs);
          json rows = json::array(), scores = json::array();
          std::map<std::string, int> lost, pitfalls;
          for (const User& u : store_.members(a.course, "student")) {
            auto it = counted.find(u.id);
            const Counted none;
            const Counted& k = it == counted.end() ? none : it->second;
            const Submission* chosen = k.by(r->policy);
            rows.push_back({{"username", u.username},
                            {"display_name", u.display_name},
                            {"submissions", k.count},
                            {"pending", k.pending},
                            {"best", brief(k.best)},
                            {"last", brief(k.last)},
                            {"counted", brief(chosen)},
                            {"late", chosen ? chosen->late : false}});
            if (!chosen) continue;
            scores.push_back(*chosen->score);
            if (auto g = store_.grade_json(chosen->id)) {
              const json gj = json::parse(*g);
              for (const json& crit : gj.value("criteria", json::array()))
                if (crit.value("points", 0.0) < crit.value("max_points", 0.0))
                  ++lost[crit.value("id", "")];
              for (const json& n : gj.value("notes", json::array()))
                ++pitfalls[n.value("pitfall", "")];
            }
          }
          const double max = r->points > 0 ? r->points : 1;
          const double width = max <= 10 ? 1 : max / 10;
          const int nbins = static_cast<int>(std::ceil(max / width));
          json bins = json::array();
          for (int i = 0; i < nbins; ++i) {
            int n = 0;
            for (const json& sc : scores) {
              const double v = sc.get<double>();
              const int b = std::min(nbins - 1, static_cast<int>(std::floor(v / width)));
              n += b == i;
            }
            bins.push_back({{"from", i * width}, {"to", (i + 1) * width}, {"count", n}});
          }
          json crit = json::array();
          for (const auto& k : r->criteria)
            crit.push_back({{"id", k.id},
                            {"title", {{"ro", k.title.ro}, {"en", k.title.en}}},
                            {"max_points", k.points},
                            {"lost_by", lost[k.id]}});
          json pit = json::array();
          for (const auto& [id, n] : pitfalls) pit.push_back({{"id", id}, {"count", n}});
          send_json(res, 200,
                    {{"course", a.course},
                     {"assignment", a.id},
                     {"policy", r->policy},
                     {"max_score", r->points},
                     {"deadline_at", time_or_null(a.deadline_ms)},
                     {"rows", rows},
                     {"scores", scores},
                     {"histogram", {{"bin_width", width}, {"bins", bins}}},
                     {"criteria", crit},
                     {"pitfalls", pit}});
        }));

  s.Post("/api/v1/submissions/" + kId + "/regrade",
         authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
           const Submission sub = require_submission(c, std::stoll(req.matches[1]));
           if (c.role_in(sub.course) != "instructor")
             fail(403, "only the course's instructors may re-grade");
           const int n = store_.enqueue(sub.id) ? 1 : 0;
           if (n && on_enqueue_) on_enqueue_();
           send_json(res, 202, {{"jobs", n}});
         }));

  s.Post(A + "/regrade",
         authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
           const Assignment a = require_assignment(c, req.matches[1], req.matches[2], true);
           int n = 0;
           for (const Submission& sub : all_of(store_, a)) n += store_.enqueue(sub.id) ? 1 : 0;
           if (n && on_enqueue_) on_enqueue_();
           send_json(res, 202, {{"jobs", n}});
         }));

  s.Put(A + "/deadline",
        authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
          const Assignment a = require_assignment(c, req.matches[1], req.matches[2], true);
          const json body = read_json(req, 1024);
          if (!body.contains("deadline_at"))
            fail(400, "\"deadline_at\" is missing (a time, or null)");
          std::optional<int64_t> ms;
          if (!body["deadline_at"].is_null()) {
            if (!body["deadline_at"].is_string())
              fail(400, "\"deadline_at\" is a string like 2026-12-20T21:59:00Z");
            ms = parse_iso8601(body["deadline_at"].get<std::string>());
            if (!ms) fail(422, "\"deadline_at\" is not a time like 2026-12-20T21:59:00Z");
          }
          store_.set_deadline(a.course, a.id, ms);
          send_json(res, 200, assignment_json(c, *store_.assignment(a.course, a.id), false));
        }));

  s.Get(
      A + "/export.csv",
      authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
        const Assignment a = require_assignment(c, req.matches[1], req.matches[2], true);
        const RubricPtr r = catalog_.rubric(a);
        const std::vector<Submission> subs = all_of(store_, a);
        const auto counted = count_by_student(subs);
        std::string out =
            "username,display_name,assignment,score,max_score,submission,submitted_at,late,"
            "status\n";
        for (const User& u : store_.members(a.course, "student")) {
          auto it = counted.find(u.id);
          const Submission* s = it == counted.end() ? nullptr : it->second.by(r->policy);
          out += csv_cell(u.username) + "," + csv_cell(u.display_name) + "," + csv_cell(a.id) + ",";
          if (s)
            out += number(*s->score) + "," + number(r->points) + "," + std::to_string(s->id) + "," +
                   iso8601(s->created_ms) + "," + (s->late ? "true" : "false") + ",graded\n";
          else
            out += "," + number(r->points) + ",,,," +
                   (it != counted.end() && it->second.pending ? "pending" : "missing") + "\n";
        }
        std::string file = a.id;
        std::replace(file.begin(), file.end(), '/', '-');
        res.set_header("Content-Disposition",
                       "attachment; filename=\"" + a.course + "-" + file + ".csv\"");
        res.set_content(out, "text/csv; charset=utf-8");
      }));

  s.Get(A + "/export/gradescope",
        authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
          const Assignment a = require_assignment(c, req.matches[1], req.matches[2], true);
          const RubricPtr r = catalog_.rubric(a);
          const std::vector<Submission> subs = all_of(store_, a);
          const auto counted = count_by_student(subs);
          json students = json::array();
          for (const User& u : store_.members(a.course, "student")) {
            auto it = counted.find(u.id);
            const Submission* s = it == counted.end() ? nullptr : it->second.by(r->policy);
            if (!s) continue;
            const auto g = store_.grade_json(s->id);
            if (!g) continue;
            students.push_back(
                {{"username", u.username},
                 {"submission", s->id},
                 {"results", grade::gradescope_results(json::parse(*g), grade::Lang::en)}});
          }
          send_json(res, 200,
                    {{"assignment", a.id},
                     {"course", a.course},
                     {"policy", r->policy},
                     {"students", students}});
        }));

  s.Post("/api/v1/courses/" + kCourse + "/roster",
         authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
           const std::string course = req.matches[1];
           require_course(c, course, true);
           if (req.get_header_value("Content-Type").find("csv") == std::string::npos)
             fail(415, "send the roster as text/csv: username,display_name");
           if (req.body.size() > (1 << 20)) fail(413, "a roster has at most 1 MiB");
           std::istringstream in(req.body);
           std::string line;
           struct Entry {
             std::string username, display;
           };
           std::vector<Entry> entries;
           std::set<std::string> seen;
           int n = 0;
           while (std::getline(in, line)) {
             ++n;
             if (line.find_first_not_of(" \r\t") == std::string::npos) continue;
             std::vector<std::string> f = csv_fields(line);
             if (n == 1 && f[0] == "username") continue;                     // the header
             if (f[0].rfind("\xEF\xBB\xBF", 0) == 0) f[0] = f[0].substr(3);  // Excel's BOM
             if (n == 1 && f[0] == "username") continue;
             if (std::string why = auth::check_username(f[0]); !why.empty())
               fail(422, "line " + std::to_string(n) + ": " + why);
             if (!seen.insert(f[0]).second)
               fail(422, "line " + std::to_string(n) + ": " + f[0] + " is there twice");
             const std::string display = f.size() > 1 && !f[1].empty() ? f[1] : f[0];
             if (display.size() > 128)
               fail(422, "line " + std::to_string(n) + ": the name is too long");
             entries.push_back({f[0], display});
           }
           if (entries.empty()) fail(422, "the roster has no students");
           if (entries.size() > 5000) fail(422, "a roster has at most 5000 students");
           // Every row was checked before anything is written; an account that is staff is not
           // made a student of the course.
           for (const Entry& e : entries)
             if (auto u = store_.user_by_name(e.username); u && u->role != "student")
               fail(422, e.username + " is an " + u->role + " account, not a student's");
           json created = json::array(), enrolled = json::array();
           for (const Entry& e : entries) {
             auto u = store_.user_by_name(e.username);
             if (!u) {
               const std::string pw = auth::new_password();
               try {
                 const int64_t id =
                     store_.create_user(e.username, e.display, "student", auth::hash_password(pw));
                 u = User{id, e.username, e.display, "student"};
                 created.push_back({{"username", e.username}, {"password", pw}});
               } catch (const DbConflict&) {
                 u = store_.user_by_name(e.username);  // made meanwhile by another request
                 enrolled.push_back(e.username);
               }
             } else {
               enrolled.push_back(e.username);
             }
             store_.add_member(course, u->id, "student");
           }
           send_json(res, 200,
                     {{"created", created},
                      {"enrolled", enrolled},
                      {"students", store_.members(course, "student").size()}});
         }));
}

}  // namespace glgrade::server
