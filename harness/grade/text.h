// Every text a student reads exists in Romanian (the course's language, the default) and English.
#pragma once

#include <string>

namespace glgrade::grade {

enum class Lang { ro, en };

// "ro" / "en"; throws std::invalid_argument for anything else.
Lang lang_from_string(const std::string& s);
const char* to_string(Lang l);

struct Text {
  std::string ro, en;
  const std::string& in(Lang l) const { return l == Lang::ro ? ro : en; }
  bool empty() const { return ro.empty() && en.empty(); }
  bool operator==(const Text&) const = default;
  // Both languages joined with `sep` (empty parts skipped).
  Text operator+(const Text& o) const;
  static Text join(const Text& a, const Text& b, const std::string& sep = " ");
};

// A number as a person writes it: at most `decimals` decimals, trailing zeros dropped, and a
// decimal comma in Romanian.
std::string num(double v, Lang l, int decimals = 2);

}  // namespace glgrade::grade
