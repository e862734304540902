// Instructors upload a rubric with its reference solution: parsed and checked as `glgrade check`
// does, kept as a draft with the reference's frames to look at, and made live by publishing it.
#include <filesystem>
#include <regex>

#include "api.h"
#include "auth.h"
#include "common/read_file.h"
#include "harness/grade/check.h"
#include "harness/grade/references.h"
#include "uploads.h"

namespace glgrade::server {
namespace fs = std::filesystem;

namespace {

// A new rubric has no golden hashes; the check says so, and publishing records the frames the
// instructor saw. Every other problem refuses the upload.
bool about_golden(const std::string& problem) {
  return problem.rfind("no golden hashes", 0) == 0 ||
         problem.find("is not the golden frame") != std::string::npos;
}

struct TempDir {
  std::string path;
  ~TempDir() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
};

}  // namespace

void Api::install_rubrics(httplib::Server& s) {
  const std::string D = "/api/v1/courses/" + kCourse + "/drafts/([0-9a-f]{64})";

  s.Post("/api/v1/courses/" + kCourse + "/rubrics",
         authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
           const std::string course = req.matches[1];
           require_course(c, course, true);
           if (!req.is_multipart_form_data())
             fail(415, "send the rubric and its files as multipart/form-data");
           if (!req.has_file("rubric"))
             fail(400, "the \"rubric\" part (the rubric's JSON file) is missing");
           const auto& part = req.get_file_value("rubric");
           if (part.content.size() > (256 << 10)) fail(413, "a rubric file has at most 256 KiB");
           std::string id;
           try {
             const json j = json::parse(part.content, nullptr, true, /*ignore_comments=*/true);
             if (j.is_object() && j.contains("id") && j["id"].is_string()) id = j["id"];
           } catch (const json::parse_error& e) {
             fail(422, std::string("the rubric is not valid JSON: ") + e.what(),
                  {{"problems", {std::string("not valid JSON: ") + e.what()}}});
           }
           if (id.empty())
             fail(422, "the rubric has no \"id\"", {{"problems", {"\"id\" is missing"}}});
           std::vector<NamedBytes> files;
           if (req.has_file("files"))
             files = uploaded_files(req, "files", config_.uploads, Names::safe);
           TempDir tmp{catalog_.data_dir() + "/drafts/check-" + auth::new_token().substr(0, 16)};
           RubricPtr r;
           const std::string name = id.substr(id.find('/') + 1);
           files.push_back({name + ".json", part.content});
           try {
             r = Catalog::load_upload(tmp.path + "/rubric", id, files, name + ".json");
           } catch (const grade::RubricError& e) {
             fail(422, std::string("rubric error: ") + e.what(), {{"problems", {e.what()}}});
           }
           grade::Environment env;
           env.cache_dir = config_.cache();
           if (config_.no_sandbox) env.policy.isolation = sandbox::Isolation::unsafe_none;
           env.policy.slot = config_.slot_base + 7;  // beside the workers' slots
           const grade::CheckReport rep = grade::check_rubric(*r, env, tmp.path + "/check");
           json problems = json::array(), notes = json::array();
           for (const std::string& p : rep.problems)
             (about_golden(p) ? notes : problems).push_back(p);
           const json check = {{"ok", problems.empty()},
                               {"problems", problems},
                               {"golden", notes},
                               {"variants", rep.variants},
                               {"seconds", rep.seconds}};
           if (!problems.empty())
             fail(422, "the rubric fails its check: " + problems[0].get<std::string>(),
                  {{"problems", problems}, {"check", check}});
           // What publishing will record as golden: the frames of this check's reference run.
           const grade::Runs ref = grade::reference_runs(*r, env);
           grade::save_golden(*r, grade::golden_of(*r, ref));
           std::vector<NamedBytes> keep;
           const fs::path folder = fs::path(r->path).parent_path();
           for (const auto& e : fs::directory_iterator(folder))
             if (e.is_regular_file())
               keep.push_back({e.path().filename().string(),
                               glgrade::read_file(e.path().string(), kMaxKeptFileBytes)});
           json frames = json::array();
           const std::string base = "/api/v1/courses/" + course + "/drafts/" + r->version;
           for (size_t i = 0; i < ref.scenarios.size() && i < r->scenarios.size(); ++i)
             for (const auto& [capture, file] : ref.scenarios[i].frame_files) {
               const std::string n = r->scenarios[i].id + "/" + capture + ".png";
               keep.push_back({"frames/" + n, glgrade::read_file(file, kMaxKeptFileBytes)});
               frames.push_back({{"scenario", r->scenarios[i].id},
                                 {"capture", capture},
                                 {"url", base + "/files/" + n}});
             }
           store_.put_rubric_files(r->version, keep);
           const auto live = store_.assignment(course, r->id);
           const json report = {{"draft", r->version},
                                {"assignment", r->id},
                                {"replaces", live ? json(live->version) : json(nullptr)},
                                {"check", check},
                                {"frames", frames},
                                {"publish", base + "/publish"}};
           store_.put_draft({r->version, course, r->id, report.dump(), now_ms()});
           send_json(res, 201, report);
         }));

  s.Get(D, authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
          require_course(c, req.matches[1], true);
          const auto d = store_.draft(req.matches[1], req.matches[2]);
          if (!d) fail(404, "no such draft");
          send_json(res, 200, json::parse(d->report_json));
        }));

  s.Get(D + R"(/files/([A-Za-z0-9._-]{1,64}/[A-Za-z0-9._-]{1,64}\.png))",
        authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
          require_course(c, req.matches[1], true);
          if (!store_.draft(req.matches[1], req.matches[2])) fail(404, "no such draft");
          const std::string want = "frames/" + req.matches[3].str();
          for (NamedBytes& f : store_.rubric_files(req.matches[2], want))
            if (f.name == want) return res.set_content(f.bytes, "image/png");
          fail(404, "no such frame");
        }));

  s.Post(D + "/publish",
         authed([this](const Caller& c, const httplib::Request& req, httplib::Response& res) {
           require_course(c, req.matches[1], true);
           const auto d = store_.draft(req.matches[1], req.matches[2]);
           if (!d) fail(404, "no such draft");
           store_.put_assignment(d->course, d->assignment, d->version, "upload");
           send_json(res, 200,
                     assignment_json(c, *store_.assignment(d->course, d->assignment), false));
         }));
}

}  // namespace glgrade::server
