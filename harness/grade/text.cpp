#include "text.h"

#include <cstdio>
#include <stdexcept>

namespace glgrade::grade {

Lang lang_from_string(const std::string& s) {
  if (s == "ro") return Lang::ro;
  if (s == "en") return Lang::en;
  throw std::invalid_argument("unknown language \"" + s.substr(0, 16) + "\" (ro or en)");
}

const char* to_string(Lang l) { return l == Lang::ro ? "ro" : "en"; }

Text Text::join(const Text& a, const Text& b, const std::string& sep) {
  auto cat = [&](const std::string& x, const std::string& y) {
    if (x.empty()) return y;
    if (y.empty()) return x;
    return x + sep + y;
  };
  return {cat(a.ro, b.ro), cat(a.en, b.en)};
}

Text Text::operator+(const Text& o) const { return join(*this, o); }

std::string num(double v, Lang l, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  if (l == Lang::ro)
    for (char& c : s) c = c == '.' ? ',' : c;
  return s;
}

}  // namespace glgrade::grade
