// What the service keeps, over either database (db.h): accounts and tokens, courses and their
// members, assignments (a rubric of a course, with its deadline), submissions with their files,
// the queue of grading jobs, and the grades with their evidence. Files and evidence live in the
// database, so API servers and workers on other machines need no shared folder.
//
// The queue follows Oban / River / graphile-worker: a job is `available`, `running` (leased by a
// worker until a deadline it renews while it grades), `done` or `failed`. A worker that dies
// leaves its job running until the lease ends; the next claim takes it again (attempts + 1). A
// grade is written only by the worker holding the job's current lease, in the transaction that
// marks the job done, keyed by the job: a job's grade exists once, whoever finishes late.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "db.h"

namespace glgrade::server {

int64_t now_ms();

struct User {
  int64_t id = 0;
  std::string username, display_name, role;  // role: student, instructor, admin
};

struct Membership {
  std::string course, title, role;  // role in the course: student or instructor
};

struct Assignment {
  std::string course, id;  // id: the rubric's ("lab02/app1")
  std::optional<int64_t> deadline_ms;
  std::string version;  // the rubric version grading uses now
  std::string source;   // builtin (rubrics/ folder) or upload (files in the database)
};

struct NamedBytes {
  std::string name, bytes;
};

// A file the grader wrote (evidence, frames, run.json) or a rubric's, read to be kept in the
// database: at most as much as one run's results channel may carry (run::kResultsCap).
inline constexpr size_t kMaxKeptFileBytes = 512ull << 20;

struct Submission {
  int64_t id = 0;
  int64_t user_id = 0;
  std::string username, display_name, course, assignment;
  int64_t created_ms = 0;
  bool late = false;
  std::string files_sha;
  std::string status = "queued";  // queued, running, graded, failed
  std::string stage = "queued";   // queued, compiling, running, comparing, graded, failed
  int attempts = 0;
  std::string error;
  // The grade in force (null before the first grade).
  std::optional<int64_t> grade_job;
  std::optional<double> score, max_score;
  std::string verdict, rubric_version;
  std::optional<int64_t> graded_ms;
  std::vector<std::pair<std::string, int64_t>> files;  // name, bytes
};

struct SubmissionFilter {
  std::optional<int64_t> user_id;
  std::string course, assignment;
  int limit = 1000;
  bool with_files = false;  // each submission's file names and sizes too
};

struct Job {
  int64_t id = 0, submission_id = 0;
  int attempt = 0;
  std::string owner;  // the lease holder: worker id + attempt (a stale holder cannot finish)
};

// What a worker hands back for a graded job.
struct GradeRecord {
  double score = 0, max_score = 0;
  std::string verdict, rubric_version;
  std::string grade_json;
  std::vector<NamedBytes> outputs;     // evidence/x.png, runs/<scenario>/x.png, run.json...
  std::optional<int64_t> reused_from;  // a job whose outputs are the same (identical resubmission)
};

struct CheckedDraft {
  std::string version, course, assignment;
  std::string report_json;
  int64_t created_ms = 0;
};

class Store {
 public:
  explicit Store(std::unique_ptr<Db> db);
  Db& db() { return *db_; }

  // ---- accounts ---------------------------------------------------------------------------
  int64_t create_user(const std::string& username, const std::string& display_name,
                      const std::string& role, const std::string& password_hash);  // DbConflict
  std::optional<std::pair<User, std::string>> user_with_hash(const std::string& username);
  std::optional<User> user_by_name(const std::string& username);
  std::vector<User> users();
  void set_password(int64_t user_id, const std::string& password_hash);
  int64_t count_users();

  void add_token(const std::string& token_hash, int64_t user_id, int64_t expires_ms);
  std::optional<User> user_of_token(const std::string& token_hash, int64_t now);
  void revoke_token(const std::string& token_hash);
  void revoke_tokens_of(int64_t user_id);

  // ---- courses ----------------------------------------------------------------------------
  bool create_course(const std::string& id, const std::string& title);  // false: exists
  bool course_exists(const std::string& id);
  void add_member(const std::string& course, int64_t user_id, const std::string& role);
  std::vector<Membership> memberships(int64_t user_id);
  std::vector<User> members(const std::string& course, const std::string& role);

  // ---- assignments ------------------------------------------------------------------------
  // Adds the assignment or moves it to `version` (its deadline is kept).
  void put_assignment(const std::string& course, const std::string& id, const std::string& version,
                      const std::string& source);
  std::vector<Assignment> assignments(const std::string& course);
  std::optional<Assignment> assignment(const std::string& course, const std::string& id);
  void set_deadline(const std::string& course, const std::string& id, std::optional<int64_t> ms);

  // Files of an uploaded rubric version (the rubric, its reference, variants...), and of drafts.
  void put_rubric_files(const std::string& version, const std::vector<NamedBytes>& files);
  std::vector<NamedBytes> rubric_files(const std::string& version, const std::string& prefix = "");
  void put_draft(const CheckedDraft& d);
  std::optional<CheckedDraft> draft(const std::string& course, const std::string& version);

  // ---- submissions and the queue ---------------------------------------------------------
  // The submission, its files and its first job, in one transaction.
  int64_t create_submission(int64_t user_id, const std::string& course,
                            const std::string& assignment, bool late, const std::string& files_sha,
                            const std::vector<NamedBytes>& files);
  std::optional<Submission> submission(int64_t id);
  std::vector<Submission> submissions(const SubmissionFilter& f);
  std::optional<std::string> submission_file(int64_t id, const std::string& name);
  std::vector<NamedBytes> submission_files(int64_t id);
  // A grade output of the submission's grade in force (evidence/x.png...).
  std::optional<std::string> output(int64_t submission_id, const std::string& name);
  std::optional<std::string> grade_json(int64_t submission_id);
  std::vector<std::string> output_names(int64_t submission_id);

  // A new job for the submission unless one waits or runs already; true when one was added.
  bool enqueue(int64_t submission_id);
  // Takes the oldest available job, or one whose lease ended; null when none. Jobs whose
  // attempts are used up are failed on the way.
  std::optional<Job> claim(const std::string& worker, int64_t lease_ms, int max_attempts);
  // Extends the lease; false when the job is no longer this holder's (it must stop).
  bool renew(const Job& job, int64_t lease_ms);
  void set_stage(const Job& job, const std::string& stage);
  // Marks the job done and the grade in force, if the holder still holds it; false otherwise
  // (and nothing is written). A second call for the same job is false too.
  bool complete(const Job& job, const GradeRecord& grade);
  // The job failed: `retry` puts it back (a fault that may pass), else the submission is failed
  // with `error`. False when the holder no longer holds it.
  bool fail(const Job& job, const std::string& error, bool retry);
  // Gives a running job back at once (a worker stopping cleanly).
  void release(const Job& job);
  // A job already done for the same files and rubric version (an identical resubmission).
  std::optional<GradeRecord> same_grade(const std::string& files_sha, const std::string& course,
                                        const std::string& assignment, const std::string& version);

  // ---- figures ----------------------------------------------------------------------------
  std::map<std::string, int64_t> jobs_by_state();
  std::map<std::string, int64_t> submissions_by_verdict();
  int64_t grades_of(int64_t submission_id);  // how many grades were ever written for it
  // Jobs waiting before the submission's own (claim takes the oldest first); null unless its
  // job waits.
  std::optional<int64_t> jobs_ahead(int64_t submission_id);
  // Jobs graded since `since_ms`, with the first and last finish times (for the queue's pace).
  struct Finished {
    int64_t count = 0, first_ms = 0, last_ms = 0;
  };
  Finished finished_since(int64_t since_ms);

 private:
  void migrate();
  std::unique_ptr<Db> db_;
};

// Opens the store named by `db` ("" = SQLite in data_dir/glgrade.db; postgresql://... ).
std::unique_ptr<Store> open_store(const std::string& db, const std::string& data_dir,
                                  int connections = 4);

}  // namespace glgrade::server
