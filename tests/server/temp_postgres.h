// A PostgreSQL server of the tests' own: initdb and pg_ctl in a temporary folder, listening only
// on a Unix socket in that folder, stopped and removed at exit. PostgreSQL refuses to run as
// root (CI runs as root): the cluster then belongs to `nobody`, and the tests, as root, reach
// its socket all the same. Each test takes a fresh database of it.
#pragma once

#include <string>

namespace glgrade::test {

class TempPostgres {
 public:
  // The one server of this test process, started on first use; throws if it cannot start.
  static TempPostgres& get();
  // A new, empty database; its URL for --db.
  std::string fresh_database();
  ~TempPostgres();

 private:
  TempPostgres();
  std::string dir_, bin_, user_;
  int port_ = 0;
  int next_ = 0;
};

}  // namespace glgrade::test
