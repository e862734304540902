#include "renames.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <sstream>

#include "prefix_names.inc"

namespace glgrade::build {
namespace {

// --- tokens -------------------------------------------------------------------------------

struct Tok {
  enum Kind { ident, punct, literal } kind;
  std::string text;
};

bool ident_start(unsigned char c) {
  return std::isalpha(c) || c == '_' || c >= 0x80;  // UTF-8 identifiers (`sferă`) too
}
bool ident_char(unsigned char c) {
  return ident_start(c) || std::isdigit(c);
}

class Lexer {
 public:
  explicit Lexer(const std::string& s) : s_(s) {}

  std::vector<Tok> run() {
    std::vector<Tok> out;
    bool line_start = true;
    while (i_ < s_.size()) {
      const unsigned char c = s_[i_];
      if (c == '\n') {
        line_start = true;
        ++i_;
      } else if (std::isspace(c)) {
        ++i_;
      } else if (splice() || comment()) {
      } else if (c == '#' && line_start) {
        directive();
      } else {
        line_start = false;
        token(out);
      }
    }
    return out;
  }

 private:
  char at(size_t k) const { return k < s_.size() ? s_[k] : '\0'; }

  bool splice() {
    if (at(i_) != '\\') return false;
    size_t k = i_ + 1;
    if (at(k) == '\r') ++k;
    if (at(k) != '\n') return false;
    i_ = k + 1;
    return true;
  }

  // A comment at i_ is skipped (true).
  bool comment() {
    if (at(i_) != '/') return false;
    if (at(i_ + 1) == '/') {
      while (i_ < s_.size() && s_[i_] != '\n')
        if (!splice()) ++i_;
      return true;
    }
    if (at(i_ + 1) == '*') {
      size_t e = s_.find("*/", i_ + 2);
      i_ = e == std::string::npos ? s_.size() : e + 2;
      return true;
    }
    return false;
  }

  // A preprocessor line, with its continuations and the comments in it.
  void directive() {
    while (i_ < s_.size() && s_[i_] != '\n') {
      if (splice() || comment()) continue;
      if (s_[i_] == '"' || s_[i_] == '\'') {
        quoted();
        continue;
      }
      ++i_;
    }
  }

  void quoted() {
    const char q = s_[i_++];
    while (i_ < s_.size() && s_[i_] != q && s_[i_] != '\n') i_ += s_[i_] == '\\' ? 2 : 1;
    if (i_ < s_.size() && s_[i_] == q) ++i_;
  }

  void raw_string() {  // at the '"' of R"delim( ... )delim"
    size_t open = s_.find('(', i_);
    if (open == std::string::npos) {
      i_ = s_.size();
      return;
    }
    const std::string end = ")" + s_.substr(i_ + 1, open - i_ - 1) + "\"";
    size_t e = s_.find(end, open);
    i_ = e == std::string::npos ? s_.size() : e + end.size();
  }

  void token(std::vector<Tok>& out) {
    const unsigned char c = s_[i_];
    if (c == '"' || c == '\'') {
      quoted();
      out.push_back({Tok::literal, ""});
      return;
    }
    if (ident_start(c)) {
      size_t b = i_;
      while (i_ < s_.size() && ident_char(s_[i_])) ++i_;
      std::string w = s_.substr(b, i_ - b);
      if (at(i_) == '"' && !w.empty() && w.back() == 'R' && w.size() <= 3) {
        raw_string();
        out.push_back({Tok::literal, ""});
      } else if (at(i_) == '"' || at(i_) == '\'') {  // L"...", u8"..."
        quoted();
        out.push_back({Tok::literal, ""});
      } else {
        out.push_back({Tok::ident, std::move(w)});
      }
      return;
    }
    if (std::isdigit(c) || (c == '.' && std::isdigit(static_cast<unsigned char>(at(i_ + 1))))) {
      while (i_ < s_.size()) {  // a pp-number: 1e+5, 0x1fUL, 1.5f, 1'000
        char d = s_[i_];
        if ((d == '+' || d == '-') && std::strchr("eEpP", s_[i_ - 1])) {
          ++i_;
        } else if (ident_char(d) || d == '.' || d == '\'') {
          ++i_;
        } else {
          break;
        }
      }
      out.push_back({Tok::literal, ""});
      return;
    }
    if (c == ':' && at(i_ + 1) == ':') {
      out.push_back({Tok::punct, "::"});
      i_ += 2;
      return;
    }
    out.push_back({Tok::punct, std::string(1, static_cast<char>(c))});
    ++i_;
  }

  const std::string& s_;
  size_t i_ = 0;
};

// --- declarations at file scope --------------------------------------------------------------

bool is_keyword(const std::string& w) {
  static const std::set<std::string> k = {
      "auto",    "break",     "case",     "char",       "const",     "continue",    "default",
      "do",      "double",    "else",     "enum",       "extern",    "float",       "for",
      "goto",    "if",        "inline",   "int",        "long",      "register",    "restrict",
      "return",  "short",     "signed",   "sizeof",     "static",    "struct",      "switch",
      "typedef", "union",     "unsigned", "void",       "volatile",  "while",       "bool",
      "class",   "constexpr", "explicit", "friend",     "mutable",   "namespace",   "operator",
      "private", "protected", "public",   "template",   "typename",  "using",       "virtual",
      "wchar_t", "_Bool",     "__inline", "__inline__", "_Noreturn", "thread_local"};
  return k.count(w) > 0;
}

// Words followed by a parenthesised operand that is not a parameter list.
bool takes_operand(const std::string& w) {
  static const std::set<std::string> k = {
      "__attribute__", "__attribute", "__declspec", "__asm__", "__asm",         "asm",
      "alignas",       "_Alignas",    "decltype",   "typeof",  "__typeof__",    "__typeof",
      "noexcept",      "throw",       "__pragma",   "_Pragma", "static_assert", "_Static_assert"};
  return k.count(w) > 0;
}

// The name of a function declarator that is no global's (Foo::f).
constexpr const char* kQualified = "::";

class Parser {
 public:
  explicit Parser(std::vector<Tok> t) : t_(std::move(t)) {}

  std::set<std::string> run() {
    while (i_ < t_.size()) scope();  // a stray '}' ends a scope(), not the file
    return defined_;
  }

 private:
  bool is(size_t k, const char* p) const {
    return k < t_.size() && t_[k].kind == Tok::punct && t_[k].text == p;
  }
  bool word(size_t k, const char* w) const {
    return k < t_.size() && t_[k].kind == Tok::ident && t_[k].text == w;
  }

  // Past the bracket group opening at i_ ((, [, { or <), nested groups included.
  void skip_group() {
    const std::string open = t_[i_].text;
    const std::string close = open == "(" ? ")" : open == "[" ? "]" : open == "{" ? "}" : ">";
    int depth = 0;
    for (; i_ < t_.size(); ++i_) {
      if (t_[i_].kind != Tok::punct) continue;
      if (t_[i_].text == open) ++depth;
      if (t_[i_].text == close && --depth == 0) {
        ++i_;
        return;
      }
    }
  }

  // Declarations until the '}' closing this scope (consumed) or the end.
  void scope() {
    while (i_ < t_.size()) {
      if (is(i_, "}")) {
        ++i_;
        return;
      }
      declaration();
    }
  }

  void enum_body() {  // at '{': enumerators are file-scope names
    ++i_;
    bool expect_name = true;
    int depth = 0;
    for (; i_ < t_.size(); ++i_) {
      const Tok& k = t_[i_];
      if (k.kind == Tok::punct) {
        if (k.text == "(" || k.text == "[" || k.text == "{") ++depth;
        if (k.text == ")" || k.text == "]") --depth;
        if (k.text == "}" && depth-- == 0) {
          ++i_;
          return;
        }
        if (k.text == "," && depth == 0) expect_name = true;
      } else if (k.kind == Tok::ident && expect_name && depth == 0) {
        defined_.insert(k.text);
        expect_name = false;
      }
    }
  }

  // Past an initializer: to the ',' or ';' ending it (not consumed), or a closing '}'.
  void skip_initializer() {
    while (i_ < t_.size()) {
      if (is(i_, ",") || is(i_, ";") || is(i_, "}")) return;
      if (is(i_, "(") || is(i_, "[") || is(i_, "{"))
        skip_group();
      else
        ++i_;
    }
  }

  // One declaration (or function definition, or anything else at file scope).
  void declaration() {
    if (word(i_, "using") || word(i_, "static_assert") || word(i_, "_Static_assert")) {
      while (i_ < t_.size() && !is(i_, ";")) is(i_, "(") ? skip_group() : void(++i_);
      ++i_;
      return;
    }
    if (word(i_, "namespace")) {
      ++i_;
      const bool named = i_ < t_.size() && t_[i_].kind == Tok::ident;
      while (i_ < t_.size() && !is(i_, "{") && !is(i_, ";")) ++i_;
      if (is(i_, ";")) {
        ++i_;
      } else if (named) {
        skip_group();  // its names are NAME::x, which meet no global
      } else {
        ++i_;
        scope();  // an unnamed namespace's names are seen unqualified
      }
      return;
    }
    if (word(i_, "extern") && i_ + 1 < t_.size() && t_[i_ + 1].kind == Tok::literal &&
        is(i_ + 2, "{")) {
      i_ += 3;
      scope();
      return;
    }
    if (word(i_, "template") && is(i_ + 1, "<")) {
      ++i_;
      skip_group();
    }

    bool is_extern = false, is_typedef = false, aggregate = false, is_enum = false;
    std::string candidate;  // the identifier just before the current token, if a declarator
    bool tag_next = false;  // the next identifier is a struct/enum tag
    std::vector<std::string> vars;
    std::string function;  // the last function declarator's name
    while (i_ < t_.size()) {
      const Tok& k = t_[i_];
      if (k.kind == Tok::literal) {
        candidate.clear();
        ++i_;
        continue;
      }
      if (k.kind == Tok::ident) {
        const std::string& w = k.text;
        if (takes_operand(w)) {
          ++i_;
          if (is(i_, "(")) skip_group();
          continue;  // `candidate` survives: int x __attribute__((unused)) = 0;
        }
        if (w == "extern") is_extern = true;
        if (w == "typedef") is_typedef = true;
        if (w == "struct" || w == "union" || w == "class" || w == "enum") {
          aggregate = true;
          is_enum = is_enum || w == "enum";
          tag_next = true;
          candidate.clear();
          ++i_;
          continue;
        }
        if (w == "operator") {  // C++ operators are never a library name
          while (i_ < t_.size() && !is(i_, "(")) ++i_;
          if (is(i_ + 1, ")")) i_ += 2;
          candidate.clear();
          function = "";
          continue;
        }
        candidate = (is_keyword(w) || tag_next) ? "" : w;
        tag_next = false;
        ++i_;
        continue;
      }
      const std::string& p = k.text;
      if (p == "::") {  // Foo::index is no global; nor is the next name
        ++i_;
        if (i_ < t_.size() && t_[i_].kind == Tok::ident) ++i_;
        candidate.clear();
        if (is(i_, "(")) {  // Cam::Cam(...) : a(1) {...}: a member function, not a global
          function = kQualified;
          skip_group();
        }
        continue;
      }
      if (p == "(") {
        if (!candidate.empty()) {
          function = candidate;
          candidate.clear();
          skip_group();
          continue;
        }
        // (*name), (CALLBACK *name): a pointer to a function, named inside the parentheses.
        size_t j = i_ + 1;
        bool pointer = false;
        while (is(j, "*") || is(j, "&") || (j < t_.size() && t_[j].kind == Tok::ident)) {
          pointer = pointer || t_[j].kind == Tok::punct;
          ++j;
        }
        if (pointer && is(j, ")") && t_[j - 1].kind == Tok::ident) vars.push_back(t_[j - 1].text);
        skip_group();
        continue;
      }
      if (p == "[") {
        if (!candidate.empty()) vars.push_back(candidate);
        candidate.clear();
        skip_group();
        continue;
      }
      if (p == "=" || p == "," || p == ";") {
        if (!candidate.empty()) vars.push_back(candidate);
        candidate.clear();
        if (p == "=") {
          ++i_;
          skip_initializer();
          continue;
        }
        ++i_;
        if (p == ";") break;
        continue;
      }
      if (p == ":" && !function.empty()) {  // a constructor's initializers, then its body
        while (i_ < t_.size() && !is(i_, "{") && !is(i_, ";"))
          is(i_, "(") ? skip_group() : void(++i_);
        continue;
      }
      if (p == "{") {
        if (is_enum && function.empty()) {
          enum_body();
        } else if (aggregate && function.empty()) {
          skip_group();  // members
        } else if (!function.empty()) {
          if (function != kQualified) defined_.insert(function);  // a function body
          skip_group();
          return;
        } else {  // int x{3};
          if (!candidate.empty()) vars.push_back(candidate);
          skip_group();
        }
        candidate.clear();
        aggregate = is_enum = tag_next = false;
        continue;
      }
      if (p == "}") return;  // the enclosing scope's: scope() consumes it
      candidate.clear();
      ++i_;
    }
    if (!is_extern || is_typedef)
      for (auto& v : vars) defined_.insert(v);
  }

  std::vector<Tok> t_;
  size_t i_ = 0;
  std::set<std::string> defined_;
};

bool in(const char* const* b, const char* const* e, const std::string& n) {
  return std::binary_search(b, e, n, [](const auto& x, const auto& y) {
    return std::string_view(x) < std::string_view(y);
  });
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  if (from.empty()) return;
  for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
    s.replace(p, from.size(), to);
}

}  // namespace

std::set<std::string> file_scope_definitions(const std::string& text) {
  return Parser(Lexer(text).run()).run();
}

std::vector<std::string> prefix_collisions(const std::set<std::string>& defined, bool c, bool cxx) {
  std::vector<std::string> out;
  for (const std::string& n : defined)
    if ((c && in(std::begin(kPrefixNamesC), std::end(kPrefixNamesC), n)) ||
        (cxx && in(std::begin(kPrefixNamesCxx), std::end(kPrefixNamesCxx), n)))
      out.push_back(n);
  return out;
}

std::string tidy_diagnostics(std::string text, const std::vector<std::string>& grader_dirs) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (line.find(kRenamesHeader) != std::string::npos) continue;
    out += line;
    out += '\n';
  }
  if (!text.empty() && text.back() != '\n' && !out.empty()) out.pop_back();
  replace_all(out, kRenamedPrefix, "");
  replace_all(out, "glgrade_user_main", "main");  // -Dmain=glgrade_user_main (build_flags.h)
  for (std::string d : grader_dirs) {
    while (d.size() > 1 && d.back() == '/') d.pop_back();
    if (!d.empty()) replace_all(out, d + "/", "<glgrade>/");
  }
  return out;
}

}  // namespace glgrade::build
