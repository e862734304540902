// SQLite back end: one database file in WAL mode (readers never wait for the writer), a few
// connections, writes serialised by SQLite itself (BEGIN IMMEDIATE takes the write lock at once,
// so two transactions never deadlock upgrading a read lock; busy_timeout waits for it).
// Writers of this process also queue on a mutex before they take a connection: SQLite's busy
// handler sleeps and polls (1, 2, 5 ... 100 ms), so under a burst of submissions a waiting
// writer overslept the lock by tens of ms (POST p99 650 ms) and held a connection the status
// polls needed meanwhile. busy_timeout remains for writers in other processes.
#include <sqlite3.h>

#include <cctype>
#include <chrono>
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

class SqliteDb : public Db {
 public:
  SqliteDb(std::vector<std::unique_ptr<Conn>> conns) : pool_(std::move(conns)) {}
  Dialect dialect() const override { return Dialect::sqlite; }
  const char* name() const override { return "sqlite"; }

  void transact(const std::function<void(Tx&)>& fn, Mode mode) override {
    std::unique_lock<std::mutex> writing(writer_, std::defer_lock);
    if (mode == Mode::write) writing.lock();
    for (int attempt = 0;; ++attempt) {
      try {
        pool_.with([&](Conn& c) {
          plain(c.db, mode == Mode::write ? "BEGIN IMMEDIATE" : "BEGIN");
          try {
            SqliteTx tx(c.db);
            fn(tx);
            plain(c.db, "COMMIT");
          } catch (...) {
            sqlite3_exec(c.db, "ROLLBACK", nullptr, nullptr, nullptr);
            throw;
          }
        });
        return;
      } catch (const Busy&) {
        if (attempt >= 50) throw DbError("the database stayed locked");
        std::this_thread::sleep_for(std::chrono::milliseconds(5 + attempt * 2));
      }
    }
  }

 private:
  std::mutex writer_;  // before pool_: a writer waiting for its turn holds no connection
  ConnectionPool<Conn> pool_;
};

}  // namespace

std::unique_ptr<Db> open_sqlite(const std::string& path, int connections) {
  std::vector<std::unique_ptr<Conn>> conns;
  for (int i = 0; i < std::max(1, connections); ++i) {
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
    conns.push_back(std::move(c));
  }
  return std::make_unique<SqliteDb>(std::move(conns));
}

}  // namespace glgrade::server
