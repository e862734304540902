// Log in and out, who am I, and the admin's accounts and courses.
#include <algorithm>
#include <regex>

#include "api.h"
#include "auth.h"
#include "common/file_names.h"

namespace glgrade::server {

namespace {
json user_json(const User& u) {
  return {{"username", u.username}, {"display_name", u.display_name}, {"role", u.role}};
}

const std::vector<std::string> kRoles = {"student", "instructor", "admin"};
}  // namespace

void Api::install_auth(httplib::Server& s) {
  s.Post("/api/v1/login", open([this](const httplib::Request& req, httplib::Response& res) {
           const json body = read_json(req, 4096);
           const std::string username = str_field(body, "username");
           const std::string password = str_field(body, "password");
           int retry = 0;
           if (!per_login_.take("login:" + username.substr(0, 64), &retry))
             throw ApiError{429, "too many log-in attempts for this name; wait", json::object(),
                            retry};
           const auto found = username.size() <= 64 && password.size() <= 256
                                  ? store_.user_with_hash(username)
                                  : std::nullopt;
           bool ok = false;
           if (found)
             ok = auth::verify_password(found->second, password);
           else
             auth::verify_nobody(password);  // the same time whether the name exists or not
           if (!ok) fail(401, "wrong user name or password");
           const std::string token = auth::new_token();
           const int64_t expires = now_ms() + config_.token_hours * 3600000LL;
           store_.add_token(auth::token_hash(token), found->first.id, expires);
           send_json(res, 200,
                     {{"token", token},
                      {"expires_at", iso8601(expires)},
                      {"expires_ms", expires},
                      {"user", user_json(found->first)}});
         }));

  s.Post("/api/v1/logout",
         authed([this](const Caller& c, const httplib::Request&, httplib::Response& res) {
           store_.revoke_token(c.token_hash);
           res.status = 204;
         }));

  s.Get("/api/v1/me",
        authed([this](const Caller& c, const httplib::Request&, httplib::Response& res) {
          json courses = json::array();
          for (const Membership& m : c.courses)
            courses.push_back({{"id", m.course}, {"title", m.title}, {"role", m.role}});
          json j = user_json(c.user);
          j["courses"] = courses;
          j["tz"] = config_.time_zone;
          j["limits"] = {
              {"max_files", config_.uploads.max_files},
              {"max_file_bytes", config_.uploads.max_file_bytes},
              {"max_total_bytes", config_.uploads.max_total_bytes},
              {"max_name_bytes", kMaxStudentNameBytes},
              {"extensions", {".c", ".cpp", ".h", ".bmp", ".rgb", ".wrl", ".zip", ".tar.gz"}}};
          send_json(res, 200, j);
        }));

  // ---- admin --------------------------------------------------------------------------------
  auto admin_only = [](const Caller& c) {
    if (!c.admin()) fail(403, "only an admin may do this");
  };

  s.Get("/api/v1/users", authed([this, admin_only](const Caller& c, const httplib::Request&,
                                                   httplib::Response& res) {
          admin_only(c);
          json out = json::array();
          for (const User& u : store_.users()) out.push_back(user_json(u));
          send_json(res, 200, out);
        }));

  s.Post("/api/v1/users", authed([this, admin_only](const Caller& c, const httplib::Request& req,
                                                    httplib::Response& res) {
           admin_only(c);
           const json body = read_json(req, 4096);
           const std::string username = str_field(body, "username");
           const std::string role = str_field(body, "role");
           std::string display = str_field(body, "display_name", false);
           std::string password = str_field(body, "password", false);
           if (std::string why = auth::check_username(username); !why.empty()) fail(422, why);
           if (std::find(kRoles.begin(), kRoles.end(), role) == kRoles.end())
             fail(422, "role must be student, instructor or admin");
           const bool made = password.empty();
           if (made) password = auth::new_password();
           if (std::string why = auth::check_password(password); !why.empty()) fail(422, why);
           if (display.empty()) display = username;
           try {
             store_.create_user(username, display.substr(0, 128), role,
                                auth::hash_password(password));
           } catch (const DbConflict&) {
             fail(409, "the user name " + username + " is taken");
           }
           json j = {{"username", username}, {"display_name", display}, {"role", role}};
           if (made) j["password"] = password;
           send_json(res, 201, j);
         }));

  s.Delete(R"(/api/v1/users/([A-Za-z0-9._@-]{1,64})/tokens)",
           authed([this, admin_only](const Caller& c, const httplib::Request& req,
                                     httplib::Response& res) {
             admin_only(c);
             const auto u = store_.user_by_name(req.matches[1]);
             if (!u) fail(404, "no such user");
             store_.revoke_tokens_of(u->id);
             res.status = 204;
           }));

  s.Post("/api/v1/courses", authed([this, admin_only](const Caller& c, const httplib::Request& req,
                                                      httplib::Response& res) {
           admin_only(c);
           const json body = read_json(req, 4096);
           const std::string id = str_field(body, "id");
           const std::string title = str_field(body, "title", false);
           static const std::regex shape("[a-z0-9][a-z0-9_-]{0,31}");
           if (!std::regex_match(id, shape))
             fail(422, "a course id has 1 to 32 lower-case letters, digits, _ or -");
           if (!store_.create_course(id, title.empty() ? id : title.substr(0, 128)))
             fail(409, "the course " + id + " exists");
           catalog_.install_builtin(id);
           send_json(res, 201, {{"id", id}, {"title", title.empty() ? id : title}});
         }));

  s.Post("/api/v1/courses/" + kCourse + "/members",
         authed([this, admin_only](const Caller& c, const httplib::Request& req,
                                   httplib::Response& res) {
           admin_only(c);
           const std::string course = req.matches[1];
           if (!store_.course_exists(course)) fail(404, "no such course");
           const json body = read_json(req, 4096);
           const std::string username = str_field(body, "username");
           const std::string role = str_field(body, "role");
           if (role != "student" && role != "instructor")
             fail(422, "a member is a student or an instructor");
           const auto u = store_.user_by_name(username);
           if (!u) fail(404, "no such user");
           store_.add_member(course, u->id, role);
           send_json(res, 200, {{"course", course}, {"username", username}, {"role", role}});
         }));
}

}  // namespace glgrade::server
