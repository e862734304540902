// The database under the store: one small interface (a transaction that runs SQL with numbered
// parameters, rows as text) with two back ends in sibling files, db_sqlite.cpp (the default, one
// file in the data folder, WAL) and db_postgres.cpp (libpqxx, for several machines). The store
// (store.h) writes its SQL once, in PostgreSQL's `$1` style; the SQLite back end renumbers it.
// Where the two dialects differ (claiming a job), the store asks dialect().
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace glgrade::server {

struct Blob {
  std::string bytes;
};
using Param = std::variant<std::nullptr_t, int64_t, double, std::string, Blob>;
using Params = std::vector<Param>;

struct Row {
  std::vector<std::optional<std::string>> cols;  // blobs come back as their bytes
  bool null(size_t i) const { return !cols.at(i).has_value(); }
  const std::string& str(size_t i) const;  // "" when null
  int64_t i64(size_t i) const;             // 0 when null
  double f64(size_t i) const;
  std::optional<int64_t> opt_i64(size_t i) const;
  std::optional<double> opt_f64(size_t i) const;
};
using Rows = std::vector<Row>;

// A unique key or another constraint refused the write (a user name taken...).
struct DbConflict : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// The database cannot be reached or refused the statement: the service's fault.
struct DbError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class Dialect { sqlite, postgres };

class Tx {
 public:
  virtual ~Tx() = default;
  virtual Rows exec(std::string_view sql, const Params& params = {}) = 0;
};

class Db {
 public:
  virtual ~Db() = default;
  virtual Dialect dialect() const = 0;
  virtual const char* name() const = 0;  // "sqlite", "postgresql"
  enum class Mode { read, write };
  // Runs `fn` in one transaction (committed when it returns, rolled back when it throws), again
  // from the start when the database reports a conflict between concurrent transactions. A read
  // transaction never waits for a writer (SQLite's WAL; PostgreSQL's MVCC).
  virtual void transact(const std::function<void(Tx&)>& fn, Mode mode = Mode::write) = 0;
  Rows exec(std::string_view sql, const Params& params = {});   // a write transaction
  Rows query(std::string_view sql, const Params& params = {});  // a read transaction
};

// `path`: the database file (created). `connections`: how many threads may read at once.
std::unique_ptr<Db> open_sqlite(const std::string& path, int connections = 4);
// `url`: postgresql://user@host:port/db or a libpq key=value string.
std::unique_ptr<Db> open_postgres(const std::string& url, int connections = 4);

}  // namespace glgrade::server
