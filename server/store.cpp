#include "store.h"

#include <chrono>
#include <map>

namespace glgrade::server {

int64_t now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

namespace {

// One schema for both dialects; {ID} and {BLOB} are the two words they spell differently.
const char* kSchema[] = {
    "CREATE TABLE IF NOT EXISTS users (id {ID}, username TEXT NOT NULL UNIQUE,"
    " display_name TEXT NOT NULL, role TEXT NOT NULL, password_hash TEXT NOT NULL,"
    " created_ms BIGINT NOT NULL)",
    "CREATE TABLE IF NOT EXISTS tokens (hash TEXT PRIMARY KEY,"
    " user_id BIGINT NOT NULL REFERENCES users(id), created_ms BIGINT NOT NULL,"
    " expires_ms BIGINT NOT NULL, revoked INTEGER NOT NULL DEFAULT 0)",
    "CREATE TABLE IF NOT EXISTS courses (id TEXT PRIMARY KEY, title TEXT NOT NULL)",
    "CREATE TABLE IF NOT EXISTS members (course TEXT NOT NULL REFERENCES courses(id),"
    " user_id BIGINT NOT NULL REFERENCES users(id), role TEXT NOT NULL,"
    " PRIMARY KEY (course, user_id))",
    "CREATE TABLE IF NOT EXISTS assignments (course TEXT NOT NULL REFERENCES courses(id),"
    " id TEXT NOT NULL, deadline_ms BIGINT, version TEXT NOT NULL, source TEXT NOT NULL,"
    " PRIMARY KEY (course, id))",
    "CREATE TABLE IF NOT EXISTS rubric_files (version TEXT NOT NULL, name TEXT NOT NULL,"
    " data {BLOB} NOT NULL, PRIMARY KEY (version, name))",
    "CREATE TABLE IF NOT EXISTS drafts (course TEXT NOT NULL, version TEXT NOT NULL,"
    " assignment TEXT NOT NULL, report TEXT NOT NULL, created_ms BIGINT NOT NULL,"
    " PRIMARY KEY (course, version))",
    "CREATE TABLE IF NOT EXISTS submissions (id {ID}, user_id BIGINT NOT NULL REFERENCES users(id),"
    " course TEXT NOT NULL, assignment TEXT NOT NULL, created_ms BIGINT NOT NULL,"
    " late INTEGER NOT NULL, files_sha TEXT NOT NULL, status TEXT NOT NULL, stage TEXT NOT NULL,"
    " error TEXT, grade_job BIGINT)",
    "CREATE INDEX IF NOT EXISTS submissions_by_assignment ON submissions(course, assignment)",
    "CREATE INDEX IF NOT EXISTS submissions_by_user ON submissions(user_id)",
    "CREATE TABLE IF NOT EXISTS submission_files ("
    " submission_id BIGINT NOT NULL REFERENCES submissions(id), name TEXT NOT NULL,"
    " data {BLOB} NOT NULL, PRIMARY KEY (submission_id, name))",
    "CREATE TABLE IF NOT EXISTS jobs (id {ID},"
    " submission_id BIGINT NOT NULL REFERENCES submissions(id), state TEXT NOT NULL,"
    " attempts INTEGER NOT NULL DEFAULT 0, owner TEXT, lease_until BIGINT,"
    " created_ms BIGINT NOT NULL, finished_ms BIGINT, error TEXT)",
    "CREATE INDEX IF NOT EXISTS jobs_by_state ON jobs(state, id)",
    "CREATE INDEX IF NOT EXISTS jobs_by_submission ON jobs(submission_id)",
    "CREATE INDEX IF NOT EXISTS jobs_by_finish ON jobs(state, finished_ms)",
    "CREATE TABLE IF NOT EXISTS grades (job_id BIGINT PRIMARY KEY REFERENCES jobs(id),"
    " submission_id BIGINT NOT NULL, score DOUBLE PRECISION NOT NULL,"
    " max_score DOUBLE PRECISION NOT NULL, verdict TEXT NOT NULL, rubric_version TEXT NOT NULL,"
    " files_sha TEXT NOT NULL, graded_ms BIGINT NOT NULL, grade_json TEXT NOT NULL,"
    " outputs_job BIGINT NOT NULL)",
    "CREATE INDEX IF NOT EXISTS grades_by_files ON grades(files_sha, rubric_version)",
    "CREATE TABLE IF NOT EXISTS outputs (job_id BIGINT NOT NULL, name TEXT NOT NULL,"
    " data {BLOB} NOT NULL, PRIMARY KEY (job_id, name))",
};

std::string dialect_sql(std::string s, Dialect d) {
  auto put = [&](const std::string& from, const std::string& to) {
    for (size_t p; (p = s.find(from)) != std::string::npos;) s.replace(p, from.size(), to);
  };
  put("{ID}", d == Dialect::sqlite ? "INTEGER PRIMARY KEY AUTOINCREMENT" : "BIGSERIAL PRIMARY KEY");
  put("{BLOB}", d == Dialect::sqlite ? "BLOB" : "BYTEA");
  return s;
}

User user_of(const Row& r, size_t at = 0) {
  return User{r.i64(at), r.str(at + 1), r.str(at + 2), r.str(at + 3)};
}

const char* kSubmissionColumns =
    "SELECT s.id, s.user_id, u.username, u.display_name, s.course, s.assignment, s.created_ms,"
    " s.late, s.files_sha, s.status, s.stage, s.error, s.grade_job, g.score, g.max_score,"
    " g.verdict, g.rubric_version, g.graded_ms,"
    " (SELECT j.attempts FROM jobs j WHERE j.submission_id = s.id ORDER BY j.id DESC LIMIT 1)"
    " FROM submissions s JOIN users u ON u.id = s.user_id"
    " LEFT JOIN grades g ON g.job_id = s.grade_job";

Submission submission_of(const Row& r) {
  Submission s;
  s.id = r.i64(0);
  s.user_id = r.i64(1);
  s.username = r.str(2);
  s.display_name = r.str(3);
  s.course = r.str(4);
  s.assignment = r.str(5);
  s.created_ms = r.i64(6);
  s.late = r.i64(7) != 0;
  s.files_sha = r.str(8);
  s.status = r.str(9);
  s.stage = r.str(10);
  s.error = r.str(11);
  s.grade_job = r.opt_i64(12);
  s.score = r.opt_f64(13);
  s.max_score = r.opt_f64(14);
  s.verdict = r.str(15);
  s.rubric_version = r.str(16);
  s.graded_ms = r.opt_i64(17);
  s.attempts = static_cast<int>(r.i64(18));
  return s;
}

}  // namespace

Store::Store(std::unique_ptr<Db> db) : db_(std::move(db)) {
  migrate();
}

void Store::migrate() {
  db_->transact([&](Tx& tx) {
    // Several servers may start at once on one PostgreSQL: one of them creates the tables.
    if (db_->dialect() == Dialect::postgres) tx.exec("SELECT pg_advisory_xact_lock(7201)");
    for (const char* s : kSchema) tx.exec(dialect_sql(s, db_->dialect()));
  });
}

// ---- accounts -------------------------------------------------------------------------------

int64_t Store::create_user(const std::string& username, const std::string& display_name,
                           const std::string& role, const std::string& hash) {
  const Rows r = db_->exec(
      "INSERT INTO users (username, display_name, role, password_hash, created_ms)"
      " VALUES ($1, $2, $3, $4, $5) RETURNING id",
      {username, display_name, role, hash, now_ms()});
  return r.at(0).i64(0);
}

std::optional<std::pair<User, std::string>> Store::user_with_hash(const std::string& username) {
  const Rows r = db_->query(
      "SELECT id, username, display_name, role, password_hash FROM users WHERE username = $1",
      {username});
  if (r.empty()) return std::nullopt;
  return std::make_pair(user_of(r[0]), r[0].str(4));
}

std::optional<User> Store::user_by_name(const std::string& username) {
  const Rows r = db_->query(
      "SELECT id, username, display_name, role FROM users WHERE username = $1", {username});
  if (r.empty()) return std::nullopt;
  return user_of(r[0]);
}

std::vector<User> Store::users() {
  std::vector<User> out;
  for (const Row& r :
       db_->query("SELECT id, username, display_name, role FROM users ORDER BY username"))
    out.push_back(user_of(r));
  return out;
}

void Store::set_password(int64_t user_id, const std::string& hash) {
  db_->exec("UPDATE users SET password_hash = $2 WHERE id = $1", {user_id, hash});
}

int64_t Store::count_users() {
  return db_->query("SELECT COUNT(*) FROM users").at(0).i64(0);
}

void Store::add_token(const std::string& token_hash, int64_t user_id, int64_t expires_ms) {
  db_->exec("INSERT INTO tokens (hash, user_id, created_ms, expires_ms) VALUES ($1, $2, $3, $4)",
            {token_hash, user_id, now_ms(), expires_ms});
}

std::optional<User> Store::user_of_token(const std::string& token_hash, int64_t now) {
  const Rows r = db_->query(
      "SELECT u.id, u.username, u.display_name, u.role FROM tokens t JOIN users u ON u.id = "
      "t.user_id"
      " WHERE t.hash = $1 AND t.revoked = 0 AND t.expires_ms > $2",
      {token_hash, now});
  if (r.empty()) return std::nullopt;
  return user_of(r[0]);
}

void Store::revoke_token(const std::string& token_hash) {
  db_->exec("UPDATE tokens SET revoked = 1 WHERE hash = $1", {token_hash});
}

void Store::revoke_tokens_of(int64_t user_id) {
  db_->exec("UPDATE tokens SET revoked = 1 WHERE user_id = $1", {user_id});
}

// ---- courses --------------------------------------------------------------------------------

bool Store::create_course(const std::string& id, const std::string& title) {
  const Rows r = db_->exec(
      "INSERT INTO courses (id, title) VALUES ($1, $2) ON CONFLICT (id) DO NOTHING RETURNING id",
      {id, title});
  return !r.empty();
}

bool Store::course_exists(const std::string& id) {
  return !db_->query("SELECT 1 FROM courses WHERE id = $1", {id}).empty();
}

void Store::add_member(const std::string& course, int64_t user_id, const std::string& role) {
  db_->exec(
      "INSERT INTO members (course, user_id, role) VALUES ($1, $2, $3)"
      " ON CONFLICT (course, user_id) DO UPDATE SET role = excluded.role",
      {course, user_id, role});
}

std::vector<Membership> Store::memberships(int64_t user_id) {
  std::vector<Membership> out;
  for (const Row& r :
       db_->query("SELECT c.id, c.title, m.role FROM members m JOIN courses c ON c.id = m.course"
                  " WHERE m.user_id = $1 ORDER BY c.id",
                  {user_id}))
    out.push_back({r.str(0), r.str(1), r.str(2)});
  return out;
}

std::vector<User> Store::members(const std::string& course, const std::string& role) {
  std::vector<User> out;
  for (const Row& r :
       db_->query("SELECT u.id, u.username, u.display_name, u.role FROM members m"
                  " JOIN users u ON u.id = m.user_id WHERE m.course = $1 AND m.role = $2"
                  " ORDER BY u.username",
                  {course, role}))
    out.push_back(user_of(r));
  return out;
}

// ---- assignments ----------------------------------------------------------------------------

void Store::put_assignment(const std::string& course, const std::string& id,
                           const std::string& version, const std::string& source) {
  db_->exec(
      "INSERT INTO assignments (course, id, version, source) VALUES ($1, $2, $3, $4)"
      " ON CONFLICT (course, id) DO UPDATE SET version = excluded.version, source = "
      "excluded.source",
      {course, id, version, source});
}

namespace {
Assignment assignment_of(const Row& r) {
  return Assignment{r.str(0), r.str(1), r.opt_i64(2), r.str(3), r.str(4)};
}
}  // namespace

std::vector<Assignment> Store::assignments(const std::string& course) {
  std::vector<Assignment> out;
  for (const Row& r : db_->query(
           "SELECT course, id, deadline_ms, version, source FROM assignments WHERE course = $1"
           " ORDER BY id",
           {course}))
    out.push_back(assignment_of(r));
  return out;
}

std::optional<Assignment> Store::assignment(const std::string& course, const std::string& id) {
  const Rows r = db_->query(
      "SELECT course, id, deadline_ms, version, source FROM assignments WHERE course = $1 AND id = "
      "$2",
      {course, id});
  if (r.empty()) return std::nullopt;
  return assignment_of(r[0]);
}

void Store::set_deadline(const std::string& course, const std::string& id,
                         std::optional<int64_t> ms) {
  db_->exec("UPDATE assignments SET deadline_ms = $3 WHERE course = $1 AND id = $2",
            {course, id, ms ? Param(*ms) : Param(nullptr)});
}

void Store::put_rubric_files(const std::string& version, const std::vector<NamedBytes>& files) {
  db_->transact([&](Tx& tx) {
    for (const NamedBytes& f : files)
      tx.exec(
          "INSERT INTO rubric_files (version, name, data) VALUES ($1, $2, $3)"
          " ON CONFLICT (version, name) DO NOTHING",
          {version, f.name, Blob{f.bytes}});
  });
}

std::vector<NamedBytes> Store::rubric_files(const std::string& version, const std::string& prefix) {
  std::vector<NamedBytes> out;
  for (const Row& r : db_->query(
           "SELECT name, data FROM rubric_files WHERE version = $1 ORDER BY name", {version}))
    if (r.str(0).rfind(prefix, 0) == 0) out.push_back({r.str(0), r.str(1)});
  return out;
}

void Store::put_draft(const CheckedDraft& d) {
  db_->exec(
      "INSERT INTO drafts (course, version, assignment, report, created_ms) VALUES ($1, $2, $3, "
      "$4, $5)"
      " ON CONFLICT (course, version) DO UPDATE SET report = excluded.report",
      {d.course, d.version, d.assignment, d.report_json, d.created_ms});
}

std::optional<CheckedDraft> Store::draft(const std::string& course, const std::string& version) {
  const Rows r = db_->query(
      "SELECT version, course, assignment, report, created_ms FROM drafts"
      " WHERE course = $1 AND version = $2",
      {course, version});
  if (r.empty()) return std::nullopt;
  return CheckedDraft{r[0].str(0), r[0].str(1), r[0].str(2), r[0].str(3), r[0].i64(4)};
}

// ---- submissions ----------------------------------------------------------------------------

int64_t Store::create_submission(int64_t user_id, const std::string& course,
                                 const std::string& assignment, bool late,
                                 const std::string& files_sha,
                                 const std::vector<NamedBytes>& files) {
  int64_t id = 0;
  const int64_t now = now_ms();
  db_->transact([&](Tx& tx) {
    id = tx.exec(
               "INSERT INTO submissions (user_id, course, assignment, created_ms, late, files_sha,"
               " status, stage) VALUES ($1, $2, $3, $4, $5, $6, 'queued', 'queued') RETURNING id",
               {user_id, course, assignment, now, static_cast<int64_t>(late), files_sha})
             .at(0)
             .i64(0);
    for (const NamedBytes& f : files)
      tx.exec("INSERT INTO submission_files (submission_id, name, data) VALUES ($1, $2, $3)",
              {id, f.name, Blob{f.bytes}});
    tx.exec("INSERT INTO jobs (submission_id, state, created_ms) VALUES ($1, 'available', $2)",
            {id, now});
  });
  return id;
}

std::optional<Submission> Store::submission(int64_t id) {
  std::optional<Submission> out;
  db_->transact(
      [&](Tx& tx) {
        const Rows r = tx.exec(std::string(kSubmissionColumns) + " WHERE s.id = $1", {id});
        if (r.empty()) return;
        out = submission_of(r[0]);
        for (const Row& f :
             tx.exec("SELECT name, length(data) FROM submission_files WHERE submission_id = $1"
                     " ORDER BY name",
                     {id}))
          out->files.emplace_back(f.str(0), f.i64(1));
      },
      Db::Mode::read);
  return out;
}

std::vector<Submission> Store::submissions(const SubmissionFilter& f) {
  std::string where = " WHERE 1 = 1";
  Params p;
  auto arg = [&](Param v) {
    p.push_back(std::move(v));
    return "$" + std::to_string(p.size());
  };
  if (f.user_id) where += " AND s.user_id = " + arg(*f.user_id);
  if (!f.course.empty()) where += " AND s.course = " + arg(f.course);
  if (!f.assignment.empty()) where += " AND s.assignment = " + arg(f.assignment);
  where += " ORDER BY s.id DESC LIMIT " + arg(static_cast<int64_t>(f.limit));
  std::vector<Submission> out;
  std::map<int64_t, size_t> at;
  db_->transact(
      [&](Tx& tx) {
        for (const Row& r : tx.exec(std::string(kSubmissionColumns) + where, p)) {
          out.push_back(submission_of(r));
          at[out.back().id] = out.size() - 1;
        }
        if (!f.with_files || out.empty()) return;
        // The files of all of them in one query, by the same filter.
        for (const Row& r :
             tx.exec("SELECT submission_id, name, length(data) FROM submission_files WHERE "
                     "submission_id IN (SELECT s.id FROM submissions s" +
                         where + ") ORDER BY submission_id, name",
                     p))
          if (auto it = at.find(r.i64(0)); it != at.end())
            out[it->second].files.emplace_back(r.str(1), r.i64(2));
      },
      Db::Mode::read);
  return out;
}

std::optional<std::string> Store::submission_file(int64_t id, const std::string& name) {
  const Rows r = db_->query(
      "SELECT data FROM submission_files WHERE submission_id = $1 AND name = $2", {id, name});
  if (r.empty()) return std::nullopt;
  return r[0].str(0);
}

std::vector<NamedBytes> Store::submission_files(int64_t id) {
  std::vector<NamedBytes> out;
  for (const Row& r : db_->query(
           "SELECT name, data FROM submission_files WHERE submission_id = $1 ORDER BY name", {id}))
    out.push_back({r.str(0), r.str(1)});
  return out;
}

std::optional<std::string> Store::output(int64_t submission_id, const std::string& name) {
  const Rows r = db_->query(
      "SELECT o.data FROM submissions s JOIN grades g ON g.job_id = s.grade_job"
      " JOIN outputs o ON o.job_id = g.outputs_job WHERE s.id = $1 AND o.name = $2",
      {submission_id, name});
  if (r.empty()) return std::nullopt;
  return r[0].str(0);
}

std::optional<std::string> Store::grade_json(int64_t submission_id) {
  const Rows r = db_->query(
      "SELECT g.grade_json FROM submissions s JOIN grades g ON g.job_id = s.grade_job"
      " WHERE s.id = $1",
      {submission_id});
  if (r.empty()) return std::nullopt;
  return r[0].str(0);
}

std::vector<std::string> Store::output_names(int64_t submission_id) {
  std::vector<std::string> out;
  for (const Row& r :
       db_->query("SELECT o.name FROM submissions s JOIN grades g ON g.job_id = s.grade_job"
                  " JOIN outputs o ON o.job_id = g.outputs_job WHERE s.id = $1 ORDER BY o.name",
                  {submission_id}))
    out.push_back(r.str(0));
  return out;
}

}  // namespace glgrade::server
