// PostgreSQL back end (libpqxx): for several API and worker processes on several machines. Every
// parameter is sent as text (blobs in bytea's hex form), so one code path binds any mix of
// types; bytea results are decoded by their column type. A serialisation failure or deadlock
// (concurrent claims) runs the transaction again; a broken connection is opened anew.
#include <chrono>
#include <pqxx/pqxx>
#include <thread>

#include "db.h"
#include "db_pool.h"

namespace glgrade::server {
namespace {

constexpr pqxx::oid kByteaOid = 17;

struct Conn {
  std::string url;
  std::unique_ptr<pqxx::connection> c;
  pqxx::connection& get() {
    if (!c || !c->is_open()) c = std::make_unique<pqxx::connection>(url);
    return *c;
  }
};

std::string hex_bytea(const std::string& b) {
  static const char* d = "0123456789abcdef";
  std::string out = "\\x";
  out.reserve(2 + b.size() * 2);
  for (unsigned char ch : b) {
    out += d[ch >> 4];
    out += d[ch & 15];
  }
  return out;
}

class PgTx : public Tx {
 public:
  explicit PgTx(pqxx::work& w) : w_(w) {}
  Rows exec(std::string_view sql, const Params& params) override {
    std::vector<std::string> text(params.size());
    std::vector<const char*> ptrs(params.size(), nullptr);
    for (size_t i = 0; i < params.size(); ++i) {
      const Param& p = params[i];
      if (std::holds_alternative<std::nullptr_t>(p)) continue;
      if (auto* v = std::get_if<int64_t>(&p))
        text[i] = std::to_string(*v);
      else if (auto* d = std::get_if<double>(&p))
        text[i] = pqxx::to_string(*d);
      else if (auto* s = std::get_if<std::string>(&p))
        text[i] = *s;
      else
        text[i] = hex_bytea(std::get<Blob>(p).bytes);
      ptrs[i] = text[i].c_str();
    }
    const pqxx::result r =
        w_.exec_params(std::string(sql), pqxx::prepare::make_dynamic_params(ptrs));
    Rows rows;
    rows.reserve(r.size());
    for (const auto& row : r) {
      Row out;
      out.cols.reserve(row.size());
      for (const auto& f : row) {
        if (f.is_null())
          out.cols.emplace_back();
        else if (f.type() == kByteaOid)
          out.cols.emplace_back(pqxx::binarystring(f).str());
        else
          out.cols.emplace_back(std::string(f.c_str(), f.size()));
      }
      rows.push_back(std::move(out));
    }
    return rows;
  }

 private:
  pqxx::work& w_;
};

class PgDb : public Db {
 public:
  explicit PgDb(std::vector<std::unique_ptr<Conn>> conns) : pool_(std::move(conns)) {}
  Dialect dialect() const override { return Dialect::postgres; }
  const char* name() const override { return "postgresql"; }

  void transact(const std::function<void(Tx&)>& fn, Mode mode) override {
    for (int attempt = 0;; ++attempt) {
      try {
        pool_.with([&](Conn& c) {
          try {
            pqxx::work w(c.get());
            if (mode == Mode::read) w.exec("SET TRANSACTION READ ONLY");
            PgTx tx(w);
            fn(tx);
            w.commit();
          } catch (const pqxx::broken_connection&) {
            c.c.reset();
            throw;
          }
        });
        return;
      } catch (const pqxx::serialization_failure& e) {
        if (attempt >= 20) throw DbError(e.what());
      } catch (const pqxx::deadlock_detected& e) {
        if (attempt >= 20) throw DbError(e.what());
      } catch (const pqxx::broken_connection& e) {
        if (attempt >= 2) throw DbError(std::string("the database went away: ") + e.what());
      } catch (const pqxx::integrity_constraint_violation& e) {
        throw DbConflict(e.what());
      } catch (const pqxx::sql_error& e) {
        throw DbError(std::string(e.what()) + " in: " + e.query().substr(0, 200));
      } catch (const pqxx::failure& e) {
        throw DbError(e.what());
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2 + attempt * 3));
    }
  }

 private:
  ConnectionPool<Conn> pool_;
};

}  // namespace

std::unique_ptr<Db> open_postgres(const std::string& url, int connections) {
  std::vector<std::unique_ptr<Conn>> conns;
  for (int i = 0; i < std::max(1, connections); ++i) {
    auto c = std::make_unique<Conn>();
    c->url = url;
    try {
      if (i == 0) c->get();  // fail now, with the reason, if the server cannot be reached
    } catch (const std::exception& e) {
      throw DbError("cannot connect to PostgreSQL: " + std::string(e.what()));
    }
    conns.push_back(std::move(c));
  }
  return std::make_unique<PgDb>(std::move(conns));
}

}  // namespace glgrade::server
