// SQLite back end: one database file in WAL mode (readers never wait for the writer), a few
// connections, writes serialised by SQLite itself (BEGIN IMMEDIATE takes the write lock at once,
// so two transactions never deadlock upgrading a read lock; busy_timeout waits for it).
// Writers of this process queue before they take a connection and are committed in groups
// (SqliteDb::write); busy_timeout remains for writers in other processes.
#include <sqlite3.h>

#include <cctype>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "db.h"
#include "db_pool.h"

namespace glgrade::server {
namespace {

struct Conn {
  sqlite3* db = nullptr;
  ~Conn() {
    if (db) sqlite3_close_v2(db);
  }
};

// "$1" -> "?1": the store writes PostgreSQL's placeholders; "?NNN" is SQLite's numbered form.
std::string renumber(std::string_view sql) {
  std::string out;
  out.reserve(sql.size());
  bool quoted = false;
  for (size_t i = 0; i < sql.size(); ++i) {
    const char c = sql[i];
    if (c == '\'') quoted = !quoted;
    if (!quoted && c == '$' && i + 1 < sql.size() &&
        std::isdigit(static_cast<unsigned char>(sql[i + 1])))
      out += '?';
    else
      out += c;
  }
  return out;
}

[[noreturn]] void fail(sqlite3* db, int rc, std::string_view what) {
  const std::string msg = std::string(what) + ": " + sqlite3_errmsg(db);
  if ((rc & 0xff) == SQLITE_CONSTRAINT) throw DbConflict(msg);
  throw DbError(msg);
}

struct Busy : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class SqliteTx : public Tx {
 public:
  explicit SqliteTx(sqlite3* db) : db_(db) {}
  Rows exec(std::string_view sql, const Params& params) override {
    const std::string text = renumber(sql);
    sqlite3_stmt* st = nullptr;
    int rc = sqlite3_prepare_v2(db_, text.c_str(), static_cast<int>(text.size()), &st, nullptr);
    if (rc != SQLITE_OK) fail(db_, rc, "prepare");
    struct Final {
      sqlite3_stmt* s;
      ~Final() { sqlite3_finalize(s); }
    } final{st};
    for (size_t i = 0; i < params.size(); ++i) {
      const int n = static_cast<int>(i + 1);
      const Param& p = params[i];
      if (std::holds_alternative<std::nullptr_t>(p))
        rc = sqlite3_bind_null(st, n);
      else if (auto* v = std::get_if<int64_t>(&p))
        rc = sqlite3_bind_int64(st, n, *v);
      else if (auto* d = std::get_if<double>(&p))
        rc = sqlite3_bind_double(st, n, *d);
      else if (auto* s = std::get_if<std::string>(&p))
        rc = sqlite3_bind_text64(st, n, s->data(), s->size(), SQLITE_TRANSIENT, SQLITE_UTF8);
      else {
        const std::string& b = std::get<Blob>(p).bytes;
        rc = sqlite3_bind_blob64(st, n, b.data(), b.size(), SQLITE_TRANSIENT);
      }
      if (rc != SQLITE_OK && rc != SQLITE_RANGE) fail(db_, rc, "bind");
    }
    Rows rows;
    for (;;) {
      rc = sqlite3_step(st);
      if (rc == SQLITE_DONE) break;
      if (rc == SQLITE_BUSY || rc == SQLITE_LOCKED) throw Busy("database busy");
      if (rc != SQLITE_ROW) fail(db_, rc, "step");
      Row row;
      const int n = sqlite3_column_count(st);
      row.cols.reserve(n);
      for (int c = 0; c < n; ++c) {
        if (sqlite3_column_type(st, c) == SQLITE_NULL) {
          row.cols.emplace_back();
          continue;
        }
        const void* data = sqlite3_column_blob(st, c);
        const int len = sqlite3_column_bytes(st, c);
        row.cols.emplace_back(std::string(static_cast<const char*>(data), data ? len : 0));
      }
      rows.push_back(std::move(row));
    }
    return rows;
  }

 private:
  sqlite3* db_;
};

void plain(sqlite3* db, const char* sql) {
  char* err = nullptr;
  const int rc = sqlite3_exec(db, sql, nullptr, nullptr, &err);
  if (rc == SQLITE_BUSY || rc == SQLITE_LOCKED) {
    sqlite3_free(err);
    throw Busy("database busy");
  }
  if (rc != SQLITE_OK) {
    std::string msg = std::string(sql) + ": " + (err ? err : "error");
    sqlite3_free(err);
    throw DbError(msg);
  }
}

// Checkpoints (copying the WAL back into the database file, and its fsync) run on a thread of
// their own: SQLite's automatic checkpoint runs inside the COMMIT that crossed the WAL's 1000
// pages, so the writer whose commit crossed it waited for the evidence PNGs of many grades to be
// copied, holding the writers' turn meanwhile. The pool's connections only count the pages.
class Checkpointer {
 public:
  explicit Checkpointer(std::unique_ptr<Conn> own) : own_(std::move(own)) {
    thread_ = std::thread([this] { loop(); });
  }
  ~Checkpointer() {
    {
      std::lock_guard<std::mutex> l(mu_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
    sqlite3_wal_checkpoint_v2(own_->db, nullptr, SQLITE_CHECKPOINT_TRUNCATE, nullptr, nullptr);
  }
  // The connections' own automatic checkpoints off; each commit tells this thread the WAL's size.
  std::vector<std::unique_ptr<Conn>> watch(std::vector<std::unique_ptr<Conn>> conns) {
    for (const auto& c : conns) {
      sqlite3_wal_autocheckpoint(c->db, 0);
      sqlite3_wal_hook(
          c->db,
          [](void* self, sqlite3*, const char*, int pages) {
            if (pages >= kPages) static_cast<Checkpointer*>(self)->cv_.notify_one();
            return SQLITE_OK;
          },
          this);
    }
    return conns;
  }

 private:
  static constexpr int kPages = 1000;  // SQLite's own automatic threshold
  void loop() {
    std::unique_lock<std::mutex> l(mu_);
    while (!stop_) {
      // Woken by a commit past the threshold, or once a second for whatever the last left.
      cv_.wait_for(l, std::chrono::seconds(1));
      if (stop_) break;
      l.unlock();
      // PASSIVE: never waits for readers or writers; what it cannot copy now it copies later.
      sqlite3_wal_checkpoint_v2(own_->db, nullptr, SQLITE_CHECKPOINT_PASSIVE, nullptr, nullptr);
      l.lock();
    }
  }
  std::unique_ptr<Conn> own_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread thread_;
};

// Runs body() between `begin` and COMMIT; rolled back when anything throws.
template <typename Body>
void in_transaction(sqlite3* db, const char* begin, Body&& body) {
  plain(db, begin);
  try {
    body();
    plain(db, "COMMIT");
  } catch (...) {
    sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

class SqliteDb : public Db {
 public:
  SqliteDb(std::vector<std::unique_ptr<Conn>> conns, std::unique_ptr<Conn> checkpoints)
      : checkpointer_(std::move(checkpoints)), pool_(checkpointer_.watch(std::move(conns))) {}
  Dialect dialect() const override { return Dialect::sqlite; }
  const char* name() const override { return "sqlite"; }

  void transact(const std::function<void(Tx&)>& fn, Mode mode) override {
    if (mode == Mode::write) return write(fn);
    for (int attempt = 0;; ++attempt) {
      try {
        pool_.with([&](Conn& c) {
          in_transaction(c.db, "BEGIN", [&] {
            SqliteTx tx(c.db);
            fn(tx);
          });
        });
        return;
      } catch (const Busy&) {
        if (attempt >= 50) throw DbError("the database stayed locked");
        std::this_thread::sleep_for(std::chrono::milliseconds(5 + attempt * 2));
      }
    }
  }

 private:
  // Group commit. Writers queue in the process (SQLite's own busy handler sleeps and polls: a
  // waiting writer overslept the lock by tens of ms and held a connection the status polls
  // needed). The first in line leads: it runs every queued writer's transaction inside one
  // SQLite transaction, each in a savepoint of its own (one that throws is rolled back alone
  // and its caller gets the exception), and commits them with one fsync. Each caller returns
  // once its work is committed, as before; a burst of submissions shares the fsyncs instead of
  // queueing for one each (POST p50 29 ms with synchronous=FULL vs 6 ms without the fsync).
  struct Pending {
    const std::function<void(Tx&)>* fn;
    std::exception_ptr error;
    bool done = false;
  };

  void write(const std::function<void(Tx&)>& fn) {
    Pending me{&fn, nullptr, false};
    std::unique_lock<std::mutex> l(queue_mu_);
    queue_.push_back(&me);
    while (!me.done) {
      if (leading_) {
        queue_cv_.wait(l);
        continue;
      }
      leading_ = true;
      std::vector<Pending*> batch;
      batch.swap(queue_);
      l.unlock();
      commit_together(batch);
      l.lock();
      leading_ = false;
      queue_cv_.notify_all();
    }
    if (me.error) std::rethrow_exception(me.error);
  }

  void commit_together(const std::vector<Pending*>& batch) {
    for (int attempt = 0;; ++attempt) {
      for (Pending* p : batch) p->error = nullptr;
      try {
        pool_.with([&](Conn& c) {
          // Busy at BEGIN IMMEDIATE: another process writes; all again.
          in_transaction(c.db, "BEGIN IMMEDIATE", [&] {
            for (Pending* p : batch) {
              plain(c.db, "SAVEPOINT one");
              try {
                SqliteTx tx(c.db);
                (*p->fn)(tx);
                plain(c.db, "RELEASE one");
              } catch (const Busy&) {
                throw;
              } catch (...) {
                p->error = std::current_exception();
                sqlite3_exec(c.db, "ROLLBACK TO one; RELEASE one", nullptr, nullptr, nullptr);
                // An I/O error or a full disk ends the whole transaction in SQLite: what
                // follows would be committed one statement at a time. The batch fails whole.
                if (sqlite3_get_autocommit(c.db))
                  throw DbError(std::string("the transaction was rolled back: ") +
                                sqlite3_errmsg(c.db));
              }
            }
          });
        });
        break;
      } catch (const Busy&) {
        if (attempt < 50) {
          std::this_thread::sleep_for(std::chrono::milliseconds(5 + attempt * 2));
          continue;
        }
        const auto e = std::make_exception_ptr(DbError("the database stayed locked"));
        for (Pending* p : batch) p->error = e;
        break;
      } catch (...) {  // the commit itself failed: nothing of the batch was written
        for (Pending* p : batch) p->error = std::current_exception();
        break;
      }
    }
    for (Pending* p : batch) p->done = true;
  }

  Checkpointer checkpointer_;  // first made, last gone: it outlives the pool's connections
  std::mutex queue_mu_;
  std::condition_variable queue_cv_;
  std::vector<Pending*> queue_;  // writers waiting; they hold no connection meanwhile
  bool leading_ = false;         // a writer is committing a batch
  ConnectionPool<Conn> pool_;
};

}  // namespace

std::unique_ptr<Db> open_sqlite(const std::string& path, int connections) {
  auto open = [&path] {
    auto c = std::make_unique<Conn>();
    const int rc =
        sqlite3_open_v2(path.c_str(), &c->db,
                        SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX, nullptr);
    if (rc != SQLITE_OK)
      throw DbError("cannot open " + path + ": " +
                    (c->db ? sqlite3_errmsg(c->db) : "out of memory"));
    sqlite3_busy_timeout(c->db, 5000);
    plain(c->db, "PRAGMA journal_mode=WAL");
    plain(c->db, "PRAGMA synchronous=FULL");  // a 202 means committed, even across a power cut
    plain(c->db, "PRAGMA foreign_keys=ON");
    return c;
  };
  std::vector<std::unique_ptr<Conn>> conns;
  for (int i = 0; i < std::max(1, connections); ++i) conns.push_back(open());
  return std::make_unique<SqliteDb>(std::move(conns), open());
}

}  // namespace glgrade::server
