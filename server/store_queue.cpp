// The queue of grading jobs (store.h): claim, lease, complete, fail; and the figures of /metrics.
#include "store.h"

namespace glgrade::server {

namespace {
const char* kHeld = "id = $1 AND state = 'running' AND owner = $2 AND attempts = $3";
Params held(const Job& j, Params more = {}) {
  Params p{j.id, j.owner, static_cast<int64_t>(j.attempt)};
  for (Param& m : more) p.push_back(std::move(m));
  return p;
}
}  // namespace

bool Store::enqueue(int64_t submission_id) {
  bool added = false;
  db_->transact([&](Tx& tx) {
    if (!tx.exec(
               "SELECT 1 FROM jobs WHERE submission_id = $1 AND state IN ('available', 'running')",
               {submission_id})
             .empty())
      return;
    tx.exec("INSERT INTO jobs (submission_id, state, created_ms) VALUES ($1, 'available', $2)",
            {submission_id, now_ms()});
    tx.exec(
        "UPDATE submissions SET status = 'queued', stage = 'queued', error = NULL WHERE id = $1",
        {submission_id});
    added = true;
  });
  return added;
}

std::optional<Job> Store::claim(const std::string& worker, int64_t lease_ms, int max_attempts) {
  std::optional<Job> job;
  const int64_t now = now_ms();
  db_->transact([&](Tx& tx) {
    // A job whose every attempt ended with its worker gone (killed, crashed, or always faulting)
    // is not tried again: its submission is failed with the reason.
    for (const Row& r : tx.exec(
             "UPDATE jobs SET state = 'failed', finished_ms = $1, owner = NULL, lease_until = NULL,"
             " error = COALESCE(error, 'the worker stopped while grading (killed or crashed)')"
             " WHERE (state = 'available' OR (state = 'running' AND lease_until < $1))"
             " AND attempts >= $2 RETURNING submission_id, attempts, error",
             {now, static_cast<int64_t>(max_attempts)}))
      tx.exec(
          "UPDATE submissions SET status = 'failed', stage = 'failed', error = $2 WHERE id = $1",
          {r.i64(0), "grading failed " + r.str(1) + " times: " + r.str(2)});
    const std::string pick =
        db_->dialect() == Dialect::postgres
            // Concurrent claimers skip each other's rows instead of waiting for them.
            ? "SELECT id FROM jobs WHERE state = 'available' OR (state = 'running' AND lease_until "
              "< $3)"
              " ORDER BY id LIMIT 1 FOR UPDATE SKIP LOCKED"
            // SQLite: BEGIN IMMEDIATE already made this transaction the only writer.
            : "SELECT id FROM jobs WHERE state = 'available' OR (state = 'running' AND lease_until "
              "< $3)"
              " ORDER BY id LIMIT 1";
    const Rows r = tx.exec(
        "UPDATE jobs SET state = 'running', attempts = attempts + 1, owner = $1, lease_until = $2"
        " WHERE id = (" +
            pick + ") RETURNING id, submission_id, attempts, owner",
        {worker, now + lease_ms, now});
    if (r.empty()) return;
    job = Job{r[0].i64(0), r[0].i64(1), static_cast<int>(r[0].i64(2)), r[0].str(3)};
    tx.exec("UPDATE submissions SET status = 'running', stage = 'compiling' WHERE id = $1",
            {job->submission_id});
  });
  return job;
}

bool Store::renew(const Job& job, int64_t lease_ms) {
  return !db_->exec(
                 std::string("UPDATE jobs SET lease_until = $4 WHERE ") + kHeld + " RETURNING id",
                 held(job, {now_ms() + lease_ms}))
              .empty();
}

void Store::set_stage(const Job& job, const std::string& stage) {
  db_->exec(std::string("UPDATE submissions SET stage = $4 WHERE id = $5 AND EXISTS"
                        " (SELECT 1 FROM jobs WHERE ") +
                kHeld + ")",
            held(job, {stage, job.submission_id}));
}

bool Store::complete(const Job& job, const GradeRecord& g) {
  bool ok = false;
  db_->transact([&](Tx& tx) {
    const int64_t now = now_ms();
    if (tx.exec(std::string("UPDATE jobs SET state = 'done', finished_ms = $4, lease_until = NULL"
                            " WHERE ") +
                    kHeld + " RETURNING id",
                held(job, {now}))
            .empty())
      return;
    const Rows s = tx.exec("SELECT files_sha FROM submissions WHERE id = $1", {job.submission_id});
    const int64_t outputs_job = g.reused_from.value_or(job.id);
    tx.exec(
        "INSERT INTO grades (job_id, submission_id, score, max_score, verdict, rubric_version,"
        " files_sha, graded_ms, grade_json, outputs_job)"
        " VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10)",
        {job.id, job.submission_id, g.score, g.max_score, g.verdict, g.rubric_version,
         s.at(0).str(0), now, g.grade_json, outputs_job});
    if (!g.reused_from)
      for (const NamedBytes& o : g.outputs)
        tx.exec("INSERT INTO outputs (job_id, name, data) VALUES ($1, $2, $3)",
                {job.id, o.name, Blob{o.bytes}});
    tx.exec(
        "UPDATE submissions SET status = 'graded', stage = 'graded', error = NULL, grade_job = $2"
        " WHERE id = $1",
        {job.submission_id, job.id});
    ok = true;
  });
  return ok;
}

bool Store::fail(const Job& job, const std::string& error, bool retry) {
  bool ok = false;
  db_->transact([&](Tx& tx) {
    if (tx.exec(std::string("UPDATE jobs SET state = $4, owner = NULL, lease_until = NULL,"
                            " error = $5, finished_ms = $6 WHERE ") +
                    kHeld + " RETURNING id",
                held(job, {retry ? "available" : "failed", error, now_ms()}))
            .empty())
      return;
    if (retry)
      tx.exec("UPDATE submissions SET status = 'queued', stage = 'queued' WHERE id = $1",
              {job.submission_id});
    else
      tx.exec(
          "UPDATE submissions SET status = 'failed', stage = 'failed', error = $2 WHERE id = $1",
          {job.submission_id, error});
    ok = true;
  });
  return ok;
}

void Store::release(const Job& job) {
  db_->transact([&](Tx& tx) {
    // A clean stop is not an attempt: the next worker starts the count where this one found it.
    if (tx.exec(std::string("UPDATE jobs SET state = 'available', owner = NULL, lease_until = NULL,"
                            " attempts = attempts - 1 WHERE ") +
                    kHeld + " RETURNING id",
                held(job))
            .empty())
      return;
    tx.exec("UPDATE submissions SET status = 'queued', stage = 'queued' WHERE id = $1",
            {job.submission_id});
  });
}

std::optional<GradeRecord> Store::same_grade(const std::string& files_sha,
                                             const std::string& course,
                                             const std::string& assignment,
                                             const std::string& version) {
  const Rows r = db_->query(
      "SELECT g.score, g.max_score, g.verdict, g.rubric_version, g.grade_json, g.outputs_job"
      " FROM grades g JOIN submissions s ON s.id = g.submission_id"
      " WHERE g.files_sha = $1 AND g.rubric_version = $2 AND s.course = $3 AND s.assignment = $4"
      " AND g.verdict <> 'internal_error' ORDER BY g.job_id LIMIT 1",
      {files_sha, version, course, assignment});
  if (r.empty()) return std::nullopt;
  GradeRecord g;
  g.score = r[0].f64(0);
  g.max_score = r[0].f64(1);
  g.verdict = r[0].str(2);
  g.rubric_version = r[0].str(3);
  g.grade_json = r[0].str(4);
  g.reused_from = r[0].i64(5);
  return g;
}

std::map<std::string, int64_t> Store::jobs_by_state() {
  std::map<std::string, int64_t> out{{"available", 0}, {"running", 0}, {"done", 0}, {"failed", 0}};
  for (const Row& r : db_->query("SELECT state, COUNT(*) FROM jobs GROUP BY state"))
    out[r.str(0)] = r.i64(1);
  return out;
}

std::map<std::string, int64_t> Store::submissions_by_verdict() {
  std::map<std::string, int64_t> out;
  for (const Row& r : db_->query(
           "SELECT COALESCE(g.verdict, s.status), COUNT(*) FROM submissions s"
           " LEFT JOIN grades g ON g.job_id = s.grade_job GROUP BY COALESCE(g.verdict, s.status)"))
    out[r.str(0)] = r.i64(1);
  return out;
}

int64_t Store::grades_of(int64_t submission_id) {
  return db_->query("SELECT COUNT(*) FROM grades WHERE submission_id = $1", {submission_id})
      .at(0)
      .i64(0);
}

std::optional<int64_t> Store::jobs_ahead(int64_t submission_id) {
  const Rows r = db_->query(
      "SELECT (SELECT COUNT(*) FROM jobs b WHERE b.state = 'available' AND b.id < j.id)"
      " FROM jobs j WHERE j.submission_id = $1 AND j.state = 'available' ORDER BY j.id LIMIT 1",
      {submission_id});
  if (r.empty()) return std::nullopt;
  return r[0].i64(0);
}

Store::Finished Store::finished_since(int64_t since_ms) {
  const Rows r = db_->query(
      "SELECT COUNT(*), COALESCE(MIN(finished_ms), 0), COALESCE(MAX(finished_ms), 0) FROM jobs"
      " WHERE state = 'done' AND finished_ms >= $1",
      {since_ms});
  return {r.at(0).i64(0), r.at(0).i64(1), r.at(0).i64(2)};
}

std::unique_ptr<Store> open_store(const std::string& db, const std::string& data_dir,
                                  int connections) {
  if (db.rfind("postgresql://", 0) == 0 || db.rfind("postgres://", 0) == 0)
    return std::make_unique<Store>(open_postgres(db, connections));
  std::string path = db;
  if (path.rfind("sqlite:", 0) == 0) path = path.substr(7);
  if (path.empty()) path = data_dir + "/glgrade.db";
  return std::make_unique<Store>(open_sqlite(path, connections));
}

}  // namespace glgrade::server
