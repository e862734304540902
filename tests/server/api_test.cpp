// Every endpoint over real HTTP, on SQLite and on PostgreSQL, with real grading: what a
// student, an instructor and an admin may do and see, and what each is refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "auth.h"
#include "service_fixture.h"

namespace glgrade::test {
namespace {

const std::string kReference = "reference_labs/lab02/app1_patrat.c";
const std::string kSwapped = "reference_labs/lab02/variants/app1/bug_up_down_swapped.c";

// Made by the first test of this process that needs it, removed when the process ends (ctest
// runs each test in a process of its own: without this, every one left a folder in /tmp).
std::string shared_cache() {
  static const struct Folder {
    std::string path = temp_dir("refcache");
    ~Folder() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  } dir;
  return dir.path;
}

// One assignment of GET /api/v1/assignments, by its id (the list holds every built-in lab).
json assignment_in(const json& list, const std::string& id) {
  for (const json& a : list)
    if (a["id"] == id) return a;
  ADD_FAILURE() << id << " is not in " << list.dump().substr(0, 300);
  return json::object();
}

class ApiTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<TestService> start(int workers = 1,
                                     const std::function<void(server::Config&)>& tweak = {}) {
    return std::make_unique<TestService>(GetParam(), workers, [&](server::Config& c) {
      c.cache_dir = shared_cache();  // the reference renders once for the whole binary
      if (tweak) tweak(c);
    });
  }
  static int64_t submitted(const httplib::Result& r) {
    EXPECT_TRUE(r);
    EXPECT_EQ(r->status, 202) << r->body;
    return json::parse(r->body).value("id", int64_t{0});
  }
};

TEST_P(ApiTest, AStudentSubmitsAndReadsTheGradeFramesAndFeedback) {
  auto svc = start();
  Http ana = svc->user("ana");
  auto r = ana.submit({{"patrat.c", read_source(kReference)}});
  const int64_t id = submitted(r);
  EXPECT_EQ(r->get_header_value("Location"), "/api/v1/submissions/" + std::to_string(id));
  std::set<std::string> stages;
  const json done = ana.wait_for(id, [&](const json& s) {
    stages.insert(s["stage"].get<std::string>());
    // Each answer before the end says when to ask again: soon while it runs.
    if (s["status"] == "running") EXPECT_EQ(s.value("poll_after_ms", 0), 500) << s.dump();
    return s["status"] == "graded" || s["status"] == "failed";
  });
  ASSERT_EQ(done["status"], "graded") << done.dump();
  EXPECT_FALSE(done.contains("poll_after_ms")) << "nothing more to ask about";
  EXPECT_FALSE(done.contains("queue"));
  EXPECT_EQ(done["score"], 10);
  EXPECT_EQ(done["verdict"], "ok");
  EXPECT_EQ(done["attempts"], 1);
  EXPECT_TRUE(stages.count("graded"));

  const json g = ana.get_json("/api/v1/submissions/" + std::to_string(id) + "/grade");
  EXPECT_EQ(g["score"], 10);
  ASSERT_EQ(g["frames"].size(), 4u) << g["frames"].dump();
  for (const json& f : g["frames"]) {
    for (const char* key : {"url", "reference_url"}) {
      auto png = ana.get(f[key].get<std::string>());
      ASSERT_TRUE(png);
      EXPECT_EQ(png->status, 200) << f[key];
      EXPECT_EQ(png->get_header_value("Content-Type"), "image/png");
      EXPECT_EQ(png->body.substr(1, 3), "PNG");
    }
  }
  bool evidence = false;
  for (const json& c : g["criteria"])
    for (const auto& [role, url] : c["evidence_urls"].items()) {
      auto png = ana.get(url.get<std::string>());
      ASSERT_TRUE(png);
      EXPECT_EQ(png->status, 200) << url;
      evidence = true;
    }
  EXPECT_TRUE(evidence) << "an image criterion keeps its reference and submission pictures";
  const std::string base = "/api/v1/submissions/" + std::to_string(id);
  auto ro = ana.get(base + "/feedback?lang=ro"), en = ana.get(base + "/feedback?lang=en");
  ASSERT_TRUE(ro && en);
  EXPECT_NE(ro->body.find("Punctaj"), std::string::npos) << ro->body.substr(0, 200);
  EXPECT_NE(en->body.find("Score"), std::string::npos);
  EXPECT_EQ(ana.get(base + "/feedback?lang=fr")->status, 400);
  const json gs = ana.get_json(base + "/gradescope");
  EXPECT_EQ(gs["score"], 10);
  EXPECT_EQ(gs["tests"].size(), 5u);
  const json run = ana.get_json(base + "/runs/keys");
  EXPECT_EQ(run["verdict"], "ok");
  EXPECT_EQ(ana.get(base + "/source/patrat.c")->body, read_source(kReference));
  const json mine = ana.get_json("/api/v1/submissions?assignment=lab02/app1");
  ASSERT_EQ(mine.size(), 1u);
  EXPECT_EQ(mine[0]["id"], id);
  const json list = ana.get_json("/api/v1/assignments");
  const json lab02 = assignment_in(list, "lab02/app1");
  ASSERT_FALSE(list.empty());
  EXPECT_EQ(lab02["mine"]["best"]["score"], 10);
  EXPECT_EQ(lab02["mine"]["submissions"], 1);
  const json one = ana.get_json("/api/v1/courses/sgc/assignments/lab02/app1");
  EXPECT_FALSE(one["statement"]["ro"].get<std::string>().empty());
  EXPECT_EQ(one["criteria"].size(), 5u);
  const json me = ana.get_json("/api/v1/me");
  EXPECT_EQ(me["role"], "student");
  EXPECT_EQ(me["courses"][0]["id"], "sgc");
}

TEST_P(ApiTest, ABuggyProgramLosesItsCriteriaWithFeedbackAndCompileErrorsAreGraded) {
  auto svc = start(2);
  Http ana = svc->user("ana");
  const int64_t bug = submitted(ana.submit({{"patrat.c", read_source(kSwapped)}}));
  const int64_t broken = submitted(ana.submit({{"patrat.c", "int main( {\n"}}));
  const json b = ana.wait_done(bug), k = ana.wait_done(broken);
  ASSERT_EQ(b["status"], "graded");
  EXPECT_LT(b["score"].get<double>(), 10);
  const json g = ana.get_json("/api/v1/submissions/" + std::to_string(bug) + "/grade");
  bool lost = false;
  for (const json& c : g["criteria"])
    if (c["id"] == "up_moves_up") {
      lost = true;
      EXPECT_EQ(c["status"], "failed");
      EXPECT_FALSE(c["feedback"].get<std::string>().empty());
    }
  EXPECT_TRUE(lost);
  ASSERT_EQ(k["status"], "graded") << "a compile error is the student's mark, not a failure";
  EXPECT_EQ(k["verdict"], "compile_error");
  EXPECT_EQ(k["score"], 0);
  const json kg = ana.get_json("/api/v1/submissions/" + std::to_string(broken) + "/grade");
  EXPECT_NE(kg["diagnostics"].get<std::string>().find("patrat.c"), std::string::npos)
      << "diagnostics name the student's file: " << kg["diagnostics"];
}

// A student's Windows names go through grading as they wrote them: full marks for the
// reference under a name with spaces and diacritics, and a compiler's message at their own
// file (cedilla ţ, upper-case extension), never at the safe name it was staged under.
TEST_P(ApiTest, WindowsFileNamesAreGradedAndNamedBackAsTheStudentWroteThem) {
  auto svc = start(2);
  Http ana = svc->user("ana");
  const int64_t good = submitted(ana.submit({{"lab 2 p\xc4\x83trat.c", read_source(kReference)}}));
  const int64_t broken = submitted(ana.submit({{"\xc5\xa3int\xc4\x83 1.C", "int main( {\n"}}));
  const json s = ana.wait_done(good), k = ana.wait_done(broken);
  ASSERT_EQ(s["status"], "graded") << s.dump();
  EXPECT_EQ(s["score"], 10) << s.dump();
  EXPECT_EQ(s["files"][0]["name"], "lab 2 p\xc4\x83trat.c");
  const json run = ana.get_json("/api/v1/submissions/" + std::to_string(good) + "/runs/keys");
  EXPECT_NE(run.dump().find("lab 2 p\xc4\x83trat.c"), std::string::npos)
      << "the run's record names the student's file";
  ASSERT_EQ(k["status"], "graded") << k.dump();
  EXPECT_EQ(k["verdict"], "compile_error");
  const json kg = ana.get_json("/api/v1/submissions/" + std::to_string(broken) + "/grade");
  const std::string diag = kg["diagnostics"].get<std::string>();
  EXPECT_NE(diag.find("\xc5\xa3int\xc4\x83 1.C:1"), std::string::npos) << diag;
  EXPECT_EQ(diag.find("tinta_1"), std::string::npos) << "the staged name leaked: " << diag;
}

TEST_P(ApiTest, OthersSubmissionsAreNotFoundAndStaffEndpointsForbidden) {
  auto svc = start(0);  // nothing needs grading here
  Http ana = svc->user("ana"), bob = svc->user("bob");
  Http admin = svc->admin();
  ASSERT_EQ(admin.post_json("/api/v1/courses", {{"id", "other"}, {"title", "Other"}})->status, 201);
  Http prof = svc->user("prof", "instructor", "other");  // teaches another course
  const int64_t id = submitted(ana.submit({{"patrat.c", read_source(kReference)}}));
  const std::string mine = "/api/v1/submissions/" + std::to_string(id);
  const std::string none = "/api/v1/submissions/999999";
  for (const std::string suffix : {"", "/grade", "/feedback", "/gradescope", "/source/patrat.c",
                                   "/runs/keys", "/files/runs/keys/initial.png"}) {
    for (Http* who : {&bob, &prof}) {
      auto theirs = who->get(mine + suffix), missing = who->get(none + suffix);
      ASSERT_TRUE(theirs && missing);
      EXPECT_EQ(theirs->status, 404) << suffix;
      EXPECT_EQ(theirs->body, missing->body)
          << "the answer must not tell that " << suffix << " exists";
    }
  }
  EXPECT_EQ(bob.post_json(mine + "/regrade", json::object())->status, 404);
  EXPECT_EQ(ana.post_json(mine + "/regrade", json::object())->status, 403);
  const std::string A = "/api/v1/courses/sgc/assignments/lab02/app1";
  for (const std::string p :
       {A + "/submissions", A + "/table", A + "/export.csv", A + "/export/gradescope",
        std::string("/api/v1/courses/sgc/students/ana/submissions")}) {
    EXPECT_EQ(ana.get(p)->status, 403) << p;
    EXPECT_EQ(prof.get(p)->status, 404) << p << ": another course's instructor";
  }
  EXPECT_EQ(ana.put_json(A + "/deadline", {{"deadline_at", nullptr}})->status, 403);
  EXPECT_EQ(ana.post_raw("/api/v1/courses/sgc/roster", "username\nx\n", "text/csv")->status, 403);
  EXPECT_EQ(prof.get("/api/v1/courses/sgc/assignments/lab02/app1")->status, 404);
  auto into_sgc =
      prof.post_parts("/api/v1/submissions", {{"assignment", "lab02/app1", "", "text/plain"},
                                              {"course", "sgc", "", "text/plain"},
                                              {"files", read_source(kReference), "patrat.c"}});
  EXPECT_EQ(into_sgc->status, 404) << "not in the course of the assignment";
  EXPECT_TRUE(prof.get_json("/api/v1/submissions").empty());
  EXPECT_EQ(ana.get("/api/v1/users")->status, 403);
  EXPECT_EQ(prof.post_json("/api/v1/users", {{"username", "x"}, {"role", "admin"}})->status, 403);
  // The instructor of the course sees it all.
  Http teacher = svc->user("teacher", "instructor", "sgc");
  EXPECT_EQ(teacher.get(mine)->status, 200);
  EXPECT_EQ(teacher.get(A + "/submissions")->status, 200);
  EXPECT_EQ(json::parse(teacher.get("/api/v1/courses/sgc/students/ana/submissions")->body).size(),
            1u);
}

TEST_P(ApiTest, TokensMissingUnknownExpiredOrRevokedAreRefused) {
  auto svc = start(0);
  Http ana = svc->user("ana");
  Http anon(svc->port());
  auto r = anon.get("/api/v1/me");
  EXPECT_EQ(r->status, 401);
  EXPECT_EQ(json::parse(r->body)["error"]["code"], "unauthenticated");
  anon.set_token("not-a-token");
  EXPECT_EQ(anon.get("/api/v1/me")->status, 401);
  // An expired token, as a day-old log-in would leave.
  const std::string old = server::auth::new_token();
  const auto u = svc->service().store().user_by_name("ana");
  svc->service().store().add_token(server::auth::token_hash(old), u->id, server::now_ms() - 1000);
  anon.set_token(old);
  EXPECT_EQ(anon.get("/api/v1/me")->status, 401);
  EXPECT_EQ(ana.get("/api/v1/me")->status, 200);
  EXPECT_EQ(ana.post_json("/api/v1/logout", json::object())->status, 204);
  EXPECT_EQ(ana.get("/api/v1/me")->status, 401) << "a token logged out is dead";
  Http again = svc->user("bea");
  Http admin = svc->admin();
  EXPECT_EQ(admin.del("/api/v1/users/bea/tokens")->status, 204);
  EXPECT_EQ(again.get("/api/v1/me")->status, 401) << "revoked by an admin";
  EXPECT_EQ(admin.del("/api/v1/users/nobody-here/tokens")->status, 404);
}

TEST_P(ApiTest, LogInFailuresLookTheSameAndPasswordsAreNotStoredInClear) {
  auto svc = start(0);
  svc->user("ana");
  Http h(svc->port());
  auto wrong = h.post_json("/api/v1/login", {{"username", "ana"}, {"password", "bad-password"}});
  auto nobody = h.post_json("/api/v1/login", {{"username", "zed"}, {"password", "bad-password"}});
  ASSERT_TRUE(wrong && nobody);
  EXPECT_EQ(wrong->status, 401);
  EXPECT_EQ(wrong->body, nobody->body);
  const auto hashed = svc->service().store().user_with_hash("ana");
  ASSERT_TRUE(hashed);
  EXPECT_EQ(hashed->second.rfind("$argon2id$", 0), 0u) << hashed->second;
  EXPECT_EQ(hashed->second.find("password-of-ana"), std::string::npos);
  const json users = svc->admin().get_json("/api/v1/users");
  EXPECT_EQ(users.dump().find("argon2"), std::string::npos) << "no hash leaves the server";
  auto dup = svc->admin().post_json("/api/v1/users", {{"username", "ana"}, {"role", "student"}});
  EXPECT_EQ(dup->status, 409);
  auto made =
      svc->admin().post_json("/api/v1/users", {{"username", "newbie"}, {"role", "student"}});
  ASSERT_EQ(made->status, 201);
  const std::string pw = json::parse(made->body)["password"];
  Http n(svc->port());
  EXPECT_NO_THROW(n.login("newbie", pw)) << "the made password works";
}

TEST_P(ApiTest, InstructorsImportTheRosterReadTheTableExportAndRegrade) {
  auto svc = start(1);
  Http teacher = svc->user("teacher", "instructor");
  auto bad = teacher.post_raw("/api/v1/courses/sgc/roster",
                              "username,display_name\nana.pop,Ana Pop\n../x,Bad\n", "text/csv");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 422);
  EXPECT_NE(bad->body.find("line 3"), std::string::npos) << bad->body;
  EXPECT_FALSE(svc->service().store().user_by_name("ana.pop")) << "a bad roster changes nothing";
  auto r = teacher.post_raw(
      "/api/v1/courses/sgc/roster",
      "username,display_name\nana.pop,Ana Pop\n\"ion.i\",\"Ionescu, Ion\"\ncarla,Carla\n",
      "text/csv");
  ASSERT_EQ(r->status, 200) << r->body;
  const json roster = json::parse(r->body);
  ASSERT_EQ(roster["created"].size(), 3u);
  std::map<std::string, std::string> pw;
  for (const json& c : roster["created"]) pw[c["username"]] = c["password"];
  Http ana(svc->port()), ion(svc->port());
  ana.login("ana.pop", pw["ana.pop"]);
  ion.login("ion.i", pw["ion.i"]);
  const int64_t a1 = submitted(ana.submit({{"patrat.c", read_source(kSwapped)}}));
  ana.wait_done(a1);
  const int64_t a2 = submitted(ana.submit({{"patrat.c", read_source(kReference)}}));
  const int64_t i1 = submitted(ion.submit({{"patrat.c", read_source(kSwapped)}}));
  ana.wait_done(a2);
  ion.wait_done(i1);
  const std::string A = "/api/v1/courses/sgc/assignments/lab02/app1";
  const json table = teacher.get_json(A + "/table");
  ASSERT_EQ(table["rows"].size(), 3u);
  std::map<std::string, json> rows;
  for (const json& row : table["rows"]) rows[row["username"]] = row;
  EXPECT_EQ(rows["ana.pop"]["submissions"], 2);
  EXPECT_EQ(rows["ana.pop"]["counted"]["score"], 10) << "policy best";
  EXPECT_EQ(rows["carla"]["counted"], nullptr);
  EXPECT_EQ(table["scores"].size(), 2u);
  int binned = 0;
  for (const json& b : table["histogram"]["bins"]) binned += b["count"].get<int>();
  EXPECT_EQ(binned, 2);
  int lost_up = -1;
  for (const json& c : table["criteria"])
    if (c["id"] == "up_moves_up") lost_up = c["lost_by"];
  EXPECT_EQ(lost_up, 1) << "ion's counted submission lost it, ana's best did not";

  // CSV: a header and one row per student, the counted score by the policy.
  auto csv = teacher.get(A + "/export.csv");
  ASSERT_EQ(csv->status, 200);
  EXPECT_NE(csv->get_header_value("Content-Type").find("text/csv"), std::string::npos);
  std::vector<std::string> lines;
  std::stringstream ss(csv->body);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 4u) << csv->body;
  EXPECT_EQ(lines[0],
            "username,display_name,assignment,score,max_score,submission,submitted_at,late,status");
  const std::regex row(
      R"(([^,]+),("[^"]*"|[^,]*),lab02/app1,([0-9.]*),10,([0-9]*),([0-9TZ:-]*),(true|false|),(graded|missing|pending))");
  std::map<std::string, std::smatch> by;
  std::vector<std::smatch> keep(3);
  for (size_t i = 1; i < lines.size(); ++i) {
    ASSERT_TRUE(std::regex_match(lines[i], keep[i - 1], row)) << lines[i];
    by[keep[i - 1][1]] = keep[i - 1];
  }
  EXPECT_EQ(by["ana.pop"][3], "10");
  EXPECT_EQ(by["ana.pop"][4], std::to_string(a2));
  EXPECT_EQ(by["ion.i"][2], "\"Ionescu, Ion\"");
  EXPECT_EQ(by["carla"][7], "missing");

  // Gradescope: results.json per student with the schema's fields.
  const json gs = teacher.get_json(A + "/export/gradescope");
  ASSERT_EQ(gs["students"].size(), 2u);
  for (const json& s : gs["students"]) {
    const json& res = s["results"];
    ASSERT_TRUE(res["score"].is_number());
    ASSERT_TRUE(res["tests"].is_array());
    double sum = 0;
    for (const json& t : res["tests"]) {
      for (const char* k : {"name", "score", "max_score", "status", "output", "visibility"})
        EXPECT_TRUE(t.contains(k)) << k;
      EXPECT_TRUE(t["status"] == "passed" || t["status"] == "failed");
      EXPECT_TRUE(t["visibility"] == "visible" || t["visibility"] == "hidden" ||
                  t["visibility"] == "after_due_date" || t["visibility"] == "after_published");
      sum += t["score"].get<double>();
    }
    EXPECT_NEAR(sum, res["score"].get<double>(), 0.01);
  }

  // Re-grade one, then all: each is a new job, each grade kept once.
  auto one =
      teacher.post_json("/api/v1/submissions/" + std::to_string(a1) + "/regrade", json::object());
  ASSERT_EQ(one->status, 202);
  EXPECT_EQ(json::parse(one->body)["jobs"], 1);
  teacher.wait_done(a1);
  auto all = teacher.post_json(A + "/regrade", json::object());
  ASSERT_EQ(all->status, 202);
  EXPECT_EQ(json::parse(all->body)["jobs"], 3);
  for (int64_t id : {a1, a2, i1}) EXPECT_EQ(teacher.wait_done(id)["status"], "graded");
  EXPECT_EQ(svc->service().store().grades_of(a1), 3);
  EXPECT_EQ(svc->service().store().grades_of(a2), 2);
}

TEST_P(ApiTest, ADeadlineMarksLateSubmissionsWithoutRefusingThem) {
  auto svc = start(0);
  Http teacher = svc->user("teacher", "instructor");
  Http ana = svc->user("ana");
  const std::string A = "/api/v1/courses/sgc/assignments/lab02/app1";
  EXPECT_EQ(teacher.put_json(A + "/deadline", {{"deadline_at", "tomorrow"}})->status, 422);
  EXPECT_EQ(teacher.put_json(A + "/deadline", json::object())->status, 400);
  auto r = teacher.put_json(A + "/deadline", {{"deadline_at", "2020-01-01T00:00:00Z"}});
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(json::parse(r->body)["deadline_at"], "2020-01-01T00:00:00Z");
  auto s = ana.submit({{"patrat.c", read_source(kReference)}});
  ASSERT_EQ(s->status, 202);
  EXPECT_EQ(json::parse(s->body)["late"], true);
  ASSERT_EQ(
      teacher.put_json(A + "/deadline", {{"deadline_at", "2999-01-01T00:00:00+02:00"}})->status,
      200);
  auto t = ana.submit({{"patrat.c", read_source(kReference) + "\n"}});
  EXPECT_EQ(json::parse(t->body)["late"], false);
  EXPECT_EQ(assignment_in(ana.get_json("/api/v1/assignments"), "lab02/app1")["deadline_at"],
            "2998-12-31T22:00:00Z");
}

TEST_P(ApiTest, AWaitingSubmissionSaysHowManyWaitBeforeItAndWhenToAskAgain) {
  auto svc = start(0);  // nothing is graded: the queue only grows
  std::vector<Http> students;
  std::vector<int64_t> ids;
  for (const char* name : {"ana", "bea", "cleo"}) {
    students.push_back(svc->user(name));
    ids.push_back(submitted(students.back().submit({{"patrat.c", read_source(kReference)}})));
  }
  auto r = students[2].get("/api/v1/submissions/" + std::to_string(ids[2]));
  ASSERT_EQ(r->status, 200) << r->body;
  const json last = json::parse(r->body);
  EXPECT_EQ(last["queue"]["ahead"], 2) << last.dump();
  EXPECT_TRUE(last["queue"]["eta_s"].is_null()) << "no job has finished: no pace to tell by";
  EXPECT_EQ(last["poll_after_ms"], 2000);
  EXPECT_EQ(r->get_header_value("X-Poll-Interval"), "2");
  const json first = students[0].get_json("/api/v1/submissions/" + std::to_string(ids[0]));
  EXPECT_EQ(first["queue"]["ahead"], 0);
}

TEST_P(ApiTest, AnIdenticalResubmissionReusesTheGrade) {
  auto svc = start(1);
  Http ana = svc->user("ana");
  const int64_t a = submitted(ana.submit({{"patrat.c", read_source(kSwapped)}}));
  const json first = ana.wait_done(a);
  const int64_t b = submitted(ana.submit({{"patrat.c", read_source(kSwapped)}}));
  const json second = ana.wait_done(b);
  EXPECT_EQ(second["score"], first["score"]);
  const json gb = ana.get_json("/api/v1/submissions/" + std::to_string(b) + "/grade");
  ASSERT_FALSE(gb["frames"].empty());
  EXPECT_EQ(ana.get(gb["frames"][0]["url"].get<std::string>())->status, 200);
  auto m = Http(svc->port()).get("/metrics");
  EXPECT_NE(m->body.find("glgrade_grades_reused_total 1"), std::string::npos) << m->body;
}

TEST_P(ApiTest, TooManySubmissionsAnswer429WithRetryAfterAndKeepNothing) {
  auto svc = start(0, [](server::Config& c) {
    c.submit_burst = 2;
    c.submit_every_seconds = 600;
  });
  Http ana = svc->user("ana");
  for (int i = 0; i < 2; ++i)
    ASSERT_EQ(ana.submit({{"patrat.c", read_source(kReference)}})->status, 202);
  auto r = ana.submit({{"patrat.c", read_source(kReference)}});
  ASSERT_EQ(r->status, 429);
  const int retry = std::stoi(r->get_header_value("Retry-After"));
  EXPECT_GT(retry, 500);
  EXPECT_LE(retry, 600);
  EXPECT_EQ(json::parse(r->body)["error"]["code"], "rate_limited");
  EXPECT_EQ(svc->service().store().submissions({}).size(), 2u);
  Http bob = svc->user("bob");
  EXPECT_EQ(bob.submit({{"patrat.c", read_source(kReference)}})->status, 202) << "per student";
  Http teacher = svc->user("teacher", "instructor");
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(teacher.submit({{"patrat.c", read_source(kReference)}})->status, 202)
        << "staff's own test submissions are not limited";
}

TEST_P(ApiTest, HealthAndMetricsAnswerWithoutAToken) {
  auto svc = start(1);
  Http h(svc->port());
  const json health = h.get_json("/healthz");
  EXPECT_EQ(health["ok"], true);
  EXPECT_EQ(health["db"], GetParam());
  EXPECT_EQ(health["workers"], 1);
  auto m = h.get("/metrics");
  ASSERT_EQ(m->status, 200);
  for (const char* name :
       {"glgrade_queue_depth{state=\"available\"}", "glgrade_grading_seconds_bucket",
        "glgrade_workers 1", "glgrade_pool_warm_runners", "glgrade_http_requests_total"})
    EXPECT_NE(m->body.find(name), std::string::npos) << name;
  auto page = h.get("/api/v1/nothing-here");
  EXPECT_EQ(page->status, 404);
  EXPECT_EQ(json::parse(page->body)["error"]["code"], "not_found");
}

// The course's lab02/app1 rubric as an instructor would upload it: the files it names beside it.
json uploadable_rubric() {
  json r = json::parse(read_source("rubrics/lab02/app1.json"), nullptr, true, true);
  r["reference"] = "app1_patrat.c";
  r["variants"] = json::array(
      {{{"files", "bug_up_down_swapped.c"}, {"loses", {"up_moves_up", "down_moves_down"}}}});
  return r;
}

std::vector<Part> rubric_parts(const json& rubric) {
  return {{"rubric", rubric.dump(), "app1.json", "application/json"},
          {"files", read_source(kReference), "app1_patrat.c"},
          {"files", read_source(kSwapped), "bug_up_down_swapped.c"}};
}

TEST_P(ApiTest, ARubricChangeIsCheckedPublishedAndRegradesWithTheNewVersion) {
  auto svc = start(1);
  Http teacher = svc->user("teacher", "instructor");
  Http ana = svc->user("ana");
  const int64_t id = submitted(ana.submit({{"patrat.c", read_source(kSwapped)}}));
  const json before = ana.wait_done(id);
  ASSERT_EQ(before["max_score"], 10);

  // Refused with the loader's or the check's words, and nothing kept.
  json typo = uploadable_rubric();
  typo["criteria"][1]["captrue"] = "initial";
  auto r = teacher.post_parts("/api/v1/courses/sgc/rubrics", rubric_parts(typo));
  ASSERT_EQ(r->status, 422) << r->body;
  EXPECT_NE(r->body.find("criteria[1]"), std::string::npos) << r->body;
  json escape = uploadable_rubric();
  escape["reference"] = "../../../etc/passwd";
  r = teacher.post_parts("/api/v1/courses/sgc/rubrics", rubric_parts(escape));
  ASSERT_EQ(r->status, 422) << r->body;
  EXPECT_NE(r->body.find("bare names"), std::string::npos) << r->body;
  json wrong = uploadable_rubric();
  wrong["variants"][0]["loses"] = {"initial"};
  r = teacher.post_parts("/api/v1/courses/sgc/rubrics", rubric_parts(wrong));
  ASSERT_EQ(r->status, 422) << r->body;
  const json refused = json::parse(r->body)["error"];
  ASSERT_FALSE(refused["problems"].empty());
  EXPECT_NE(refused["problems"][0].get<std::string>().find("must lose exactly"), std::string::npos)
      << refused.dump();
  EXPECT_EQ(
      ana.post_parts("/api/v1/courses/sgc/rubrics", rubric_parts(uploadable_rubric()))->status,
      403);

  // A change: LEFT is worth 3 points now, 12 in all.
  json changed = uploadable_rubric();
  changed["points"] = 12;
  for (json& c : changed["criteria"])
    if (c["id"] == "left_still_moves_left") c["points"] = 3;
  r = teacher.post_parts("/api/v1/courses/sgc/rubrics", rubric_parts(changed));
  ASSERT_EQ(r->status, 201) << r->body;
  const json draft = json::parse(r->body);
  EXPECT_EQ(draft["check"]["ok"], true);
  EXPECT_EQ(draft["check"]["variants"], 1);
  ASSERT_EQ(draft["frames"].size(), 4u);
  EXPECT_EQ(teacher.get(draft["frames"][0]["url"].get<std::string>())->status, 200);
  EXPECT_EQ(ana.get(draft["frames"][0]["url"].get<std::string>())->status, 403);
  EXPECT_EQ(assignment_in(ana.get_json("/api/v1/assignments"), "lab02/app1")["points"], 10)
      << "not live before publishing";
  r = teacher.post_json(draft["publish"].get<std::string>(), json::object());
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(json::parse(r->body)["rubric_version"], draft["draft"]);
  EXPECT_EQ(assignment_in(ana.get_json("/api/v1/assignments"), "lab02/app1")["points"], 12);
  EXPECT_EQ(ana.get_json("/api/v1/submissions/" + std::to_string(id))["max_score"], 10)
      << "a grade stays as it was until re-graded";
  ASSERT_EQ(teacher.post_json("/api/v1/courses/sgc/assignments/lab02/app1/regrade", json::object())
                ->status,
            202);
  const json after = teacher.wait_done(id);
  EXPECT_EQ(after["max_score"], 12);
  EXPECT_EQ(after["rubric_version"], draft["draft"]);
  EXPECT_EQ(after["score"], before["score"].get<double>() + 2)
      << "LEFT still works in the buggy program";
}

INSTANTIATE_TEST_SUITE_P(Backends, ApiTest, ::testing::Values("sqlite", "postgresql"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace glgrade::test
