#include <cstdlib>

#include "db.h"

namespace glgrade::server {

namespace {
const std::string kEmpty;
}

const std::string& Row::str(size_t i) const {
  return cols.at(i) ? *cols[i] : kEmpty;
}
int64_t Row::i64(size_t i) const {
  return cols.at(i) ? std::strtoll(cols[i]->c_str(), nullptr, 10) : 0;
}
double Row::f64(size_t i) const {
  return cols.at(i) ? std::strtod(cols[i]->c_str(), nullptr) : 0;
}
std::optional<int64_t> Row::opt_i64(size_t i) const {
  if (!cols.at(i)) return std::nullopt;
  return i64(i);
}
std::optional<double> Row::opt_f64(size_t i) const {
  if (!cols.at(i)) return std::nullopt;
  return f64(i);
}

Rows Db::exec(std::string_view sql, const Params& params) {
  Rows r;
  transact([&](Tx& t) { r = t.exec(sql, params); }, Mode::write);
  return r;
}

Rows Db::query(std::string_view sql, const Params& params) {
  Rows r;
  transact([&](Tx& t) { r = t.exec(sql, params); }, Mode::read);
  return r;
}

}  // namespace glgrade::server
