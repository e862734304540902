// glgrade-server: `glgrade serve`, `glgrade worker` and `glgrade admin`. A binary of its own
// (glgrade execs it) because it links the grading pipeline (OpenCV), the HTTP server and the
// database clients, none of which `glgrade run` should load.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "auth.h"
#include "harness/grade/rubric.h"
#include "service.h"

using namespace glgrade;
using namespace glgrade::server;

namespace {

// Options of serve and worker, each also a GLGRADE_* variable (for containers) and a key of
// the --config file (INI/TOML: `listen = "0.0.0.0:8080"`).
void add_common(CLI::App& app, Config& c, std::string& listen) {
  app.set_config("--config", "", "a file of these options (key = value)");
  app.add_option("--data", c.data_dir, "data folder (SQLite database, caches)")
      ->envname("GLGRADE_DATA")
      ->capture_default_str();
  app.add_option("--db", c.db, "postgresql://user@host/db to share one database among machines")
      ->envname("GLGRADE_DB");
  app.add_option("--rubrics", c.rubrics_dir, "the course's rubrics folder")
      ->envname("GLGRADE_RUBRICS");
  app.add_option("--workers", c.workers, "grading workers in this process")
      ->envname("GLGRADE_WORKERS")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  app.add_option("--slot-base", c.slot_base,
                 "first sandbox slot (several processes on one machine)")
      ->envname("GLGRADE_SLOT_BASE")
      ->check(CLI::Range(0, 4000));
  app.add_option("--lease-seconds", c.lease_seconds, "a job's lease, renewed while grading")
      ->envname("GLGRADE_LEASE_SECONDS")
      ->check(CLI::Range(1, 3600))
      ->capture_default_str();
  app.add_option("--max-attempts", c.max_attempts, "tries before a job fails")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  app.add_flag("--no-sandbox", c.no_sandbox, "grade without isolation (only your own programs)");
  app.add_flag("--no-shader-cache", c.no_shader_cache,
               "compile every run's shaders afresh (docs/sandbox.md, \"The shader cache\")")
      ->envname("GLGRADE_NO_SHADER_CACHE");
  app.add_flag("--quiet", c.quiet, "no start-up banner");
  (void)listen;
}

bool split_listen(const std::string& listen, Config& c) {
  const size_t colon = listen.rfind(':');
  if (colon == std::string::npos) return false;
  c.host = listen.substr(0, colon);
  try {
    c.port = std::stoi(listen.substr(colon + 1));
  } catch (const std::exception&) {
    return false;
  }
  return c.port >= 0 && c.port < 65536 && !c.host.empty();
}

int serve_command(int argc, char** argv, bool api) {
  Config c;
  std::string listen = "127.0.0.1:8080";
  CLI::App app{
      api ? "The grading service: HTTP API (docs/api.md), workers, the web pages."
          : "A grading worker: takes jobs from the shared database (--db) and grades them.",
      api ? "glgrade serve" : "glgrade worker"};
  add_common(app, c, listen);
  if (api) {
    app.add_option("--listen", listen, "HOST:PORT")
        ->envname("GLGRADE_LISTEN")
        ->capture_default_str();
    app.add_option("--web", c.web_dir, "folder of the static pages")->envname("GLGRADE_WEB");
    app.add_option("--course", c.course, "course made on first start with every assignment")
        ->envname("GLGRADE_COURSE")
        ->capture_default_str();
    app.add_option("--admin", c.admin_user, "the first account's name")->capture_default_str();
    app.add_option("--token-hours", c.token_hours, "how long a log-in lasts")
        ->check(CLI::Range(1, 24 * 90))
        ->capture_default_str();
    app.add_option("--submit-burst", c.submit_burst, "submissions a student may make at once")
        ->envname("GLGRADE_SUBMIT_BURST")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str();
    app.add_option("--submit-every", c.submit_every_seconds, "then one per this many seconds")
        ->envname("GLGRADE_SUBMIT_EVERY")
        ->check(CLI::Range(0.0, 86400.0))
        ->capture_default_str();
    app.add_option("--requests-per-second", c.requests_per_second, "per token")
        ->check(CLI::Range(0.1, 100000.0))
        ->capture_default_str();
    app.add_option("--http-threads", c.http_threads)
        ->check(CLI::Range(2, 1024))
        ->capture_default_str();
  } else {
    c.serve_api = false;
    c.course.clear();
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (api && !split_listen(listen, c)) {
    std::fprintf(stderr, "glgrade serve: --listen %s: expected HOST:PORT\n", listen.c_str());
    return 2;
  }
  if (const char* pw = std::getenv("GLGRADE_ADMIN_PASSWORD")) c.admin_password = pw;
  if (!api && c.workers == 0) {
    std::fprintf(stderr, "glgrade worker: --workers 0 leaves nothing to do\n");
    return 2;
  }
  return run_until_signal(c);
}

int admin_command(int argc, char** argv) {
  CLI::App app{"Accounts and courses, straight in the database (no server needed).",
               "glgrade admin"};
  std::string data = "glgrade-data", db;
  app.add_option("--data", data, "data folder")->envname("GLGRADE_DATA")->capture_default_str();
  app.add_option("--db", db, "postgresql://...")->envname("GLGRADE_DB");
  app.require_subcommand(1);
  std::string username, role = "student", name, password, course;
  auto* create = app.add_subcommand("create-user", "make an account (prints a made password)");
  create->add_option("username", username)->required();
  create->add_option("--role", role)
      ->check(CLI::IsMember({"student", "instructor", "admin"}))
      ->capture_default_str();
  create->add_option("--name", name, "display name");
  create->add_option("--password", password, "(default: $GLGRADE_NEW_PASSWORD, else one is made)");
  create->add_option("--course", course, "enrol in this course (as student or instructor)");
  auto* setpw = app.add_subcommand("set-password", "change a password (revokes its tokens)");
  setpw->add_option("username", username)->required();
  setpw->add_option("--password", password);
  auto* revoke = app.add_subcommand("revoke-tokens", "log an account out everywhere");
  revoke->add_option("username", username)->required();
  auto* list = app.add_subcommand("list-users", "the accounts");
  auto* member = app.add_subcommand("add-member", "enrol an account in a course");
  member->add_option("course", course)->required();
  member->add_option("username", username)->required();
  member->add_option("--role", role)
      ->check(CLI::IsMember({"student", "instructor"}))
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    auth::init();
    std::filesystem::create_directories(data);
    auto store = open_store(db, data, 1);
    if (password.empty())
      if (const char* p = std::getenv("GLGRADE_NEW_PASSWORD")) password = p;
    const bool made = password.empty() && (create->parsed() || setpw->parsed());
    if (made) password = auth::new_password();
    if (create->parsed() || setpw->parsed())
      if (std::string why = auth::check_password(password); !why.empty()) {
        std::fprintf(stderr, "glgrade admin: %s\n", why.c_str());
        return 2;
      }
    if (create->parsed()) {
      if (std::string why = auth::check_username(username); !why.empty()) {
        std::fprintf(stderr, "glgrade admin: %s\n", why.c_str());
        return 2;
      }
      const int64_t id = store->create_user(username, name.empty() ? username : name, role,
                                            auth::hash_password(password));
      if (!course.empty()) {
        if (!store->course_exists(course)) {
          std::fprintf(stderr, "glgrade admin: no course %s (glgrade serve makes it)\n",
                       course.c_str());
          return 2;
        }
        store->add_member(course, id, role == "student" ? "student" : "instructor");
      }
      std::printf("made %s (%s)%s%s\n", username.c_str(), role.c_str(), made ? "; password: " : "",
                  made ? password.c_str() : "");
    } else if (setpw->parsed() || revoke->parsed() || member->parsed()) {
      const auto u = store->user_by_name(username);
      if (!u) {
        std::fprintf(stderr, "glgrade admin: no user %s\n", username.c_str());
        return 2;
      }
      if (setpw->parsed()) {
        store->set_password(u->id, auth::hash_password(password));
        store->revoke_tokens_of(u->id);
        std::printf("password of %s changed%s%s\n", username.c_str(), made ? ": " : "",
                    made ? password.c_str() : "");
      } else if (revoke->parsed()) {
        store->revoke_tokens_of(u->id);
        std::printf("every token of %s revoked\n", username.c_str());
      } else {
        if (!store->course_exists(course)) {
          std::fprintf(stderr, "glgrade admin: no course %s\n", course.c_str());
          return 2;
        }
        store->add_member(course, u->id, role);
        std::printf("%s is a %s of %s\n", username.c_str(), role.c_str(), course.c_str());
      }
    } else if (list->parsed()) {
      for (const User& u : store->users())
        std::printf("%-24s %-10s %s\n", u.username.c_str(), u.role.c_str(), u.display_name.c_str());
    }
    return 0;
  } catch (const DbConflict&) {
    std::fprintf(stderr, "glgrade admin: the user name %s is taken\n", username.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glgrade admin: %s\n", e.what());
    return 3;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs("usage: glgrade-server serve|worker|admin ...\n", stderr);
    return 2;
  }
  const std::string cmd = argv[1];
  if (cmd == "serve") return serve_command(argc - 1, argv + 1, true);
  if (cmd == "worker") return serve_command(argc - 1, argv + 1, false);
  if (cmd == "admin") return admin_command(argc - 1, argv + 1);
  std::fprintf(stderr, "glgrade-server: unknown command \"%s\"\n", cmd.c_str());
  return 2;
}
