#include "compile.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <stdexcept>

#include "build_flags.h"
#include "renames.h"

namespace glgrade::build {
namespace {

std::vector<std::string> split(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

bool is_ident(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// `word` as a whole identifier anywhere in `text` (comments and strings included: the check
// only ever sends a file to gcc, which is always correct).
bool has_identifier(const std::string& text, const std::string& word) {
  for (size_t p = text.find(word); p != std::string::npos; p = text.find(word, p + 1)) {
    bool start = p == 0 || !is_ident(text[p - 1]);
    bool end = p + word.size() >= text.size() || !is_ident(text[p + word.size()]);
    if (start && end) return true;
  }
  return false;
}

}  // namespace

Compiler compiler_from_string(const std::string& s) {
  if (s == "auto") return Compiler::automatic;
  if (s == "gcc") return Compiler::gcc;
  if (s == "tcc") return Compiler::tcc;
  throw std::invalid_argument("unknown compiler \"" + s + "\" (auto, gcc or tcc)");
}

const char* to_string(Compiler c) {
  switch (c) {
    case Compiler::gcc:
      return "gcc";
    case Compiler::tcc:
      return "tcc";
    default:
      return "auto";
  }
}

std::string tcc_unsuitable(const std::string& name, const std::string& text) {
  if (is_cxx(name)) return name + " is C++";
  for (const char* w : {"constructor", "__constructor__", "destructor", "__destructor__"})
    if (has_identifier(text, w)) return name + " mentions " + std::string(w);
  return "";
}

std::string extension(const std::string& name) {
  auto dot = name.rfind('.');
  if (dot == std::string::npos) return "";
  std::string e = name.substr(dot + 1);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

bool is_source(const std::string& name) {
  std::string e = extension(name);
  return e == "c" || e == "cpp" || e == "cc" || e == "cxx";
}

bool is_cxx(const std::string& name) {
  return is_source(name) && extension(name) != "c";
}

std::vector<std::string> command(const Request& r, const Toolchain& t) {
  const bool any_cxx = std::any_of(r.sources.begin(), r.sources.end(), is_cxx);
  // One driver call compiles and links; -x picks the language per file, since g++ would take
  // a .c file for C++ and Visual C compiled .c as C.
  std::vector<std::string> cmd = {any_cxx ? GLGRADE_CXX : GLGRADE_CC};
  for (const std::string& f : split(GLGRADE_STUDENT_FLAGS)) cmd.push_back(f);
  if (any_cxx) cmd.push_back(GLGRADE_STUDENT_CXX_STD);  // as the C++ header was precompiled
  cmd.insert(cmd.end(),
             {"-I" + t.pch_dir, "-I" + t.include_dir, "-I.", "-include", "glgrade_prefix.h"});
  // After the (precompiled) prefix: it renames the submission's own definitions only.
  if (!r.renames.empty()) cmd.insert(cmd.end(), {"-include", r.renames});
  for (const std::string& s : r.sources) {
    if (!is_source(s)) continue;
    cmd.push_back(is_cxx(s) ? "-xc++" : "-xc");
    cmd.push_back(s);
  }
  // -Bsymbolic: the program's own functions and globals are the ones its code uses, as in the
  // executable Visual C linked; without it libc's sync, index or usleep would interpose them.
  cmd.insert(cmd.end(), {"-xnone", "-shared", "-Wl,-Bsymbolic",
                         "-Wl,@" + t.runtime_dir + "/wrap.rsp", "-Wl,--no-undefined",
                         "-L" + t.runtime_dir, "-lglgrade_runtime", "-lm", "-o", r.output});
  return cmd;
}

Outcome compile(const Request& r, const Toolchain& t, const sandbox::Spec& base,
                const sandbox::Policy& policy) {
  sandbox::Spec spec = base;
  spec.argv = command(r, t);
  spec.cwd = r.src_dir;
  // The compiler's output is the student's diagnostics: stdout and stderr in one channel.
  spec.outputs = {{1, 64 << 10}, {2, 64 << 10}};
  Outcome o;
  o.step = sandbox::run(spec, policy);
  const std::string& out = o.step.outputs.size() > 0 ? o.step.outputs[0].data : std::string();
  const std::string& err = o.step.outputs.size() > 1 ? o.step.outputs[1].data : std::string();
  o.diagnostics = tidy_diagnostics(out + err, {t.pch_dir, t.include_dir, t.runtime_dir});
  o.diagnostics_truncated = (o.step.outputs.size() > 1 && o.step.outputs[1].truncated) ||
                            (!o.step.outputs.empty() && o.step.outputs[0].truncated);
  o.ok = o.step.verdict == sandbox::Verdict::ok;
  return o;
}

}  // namespace glgrade::build
