#include "student_so.h"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace glgrade::trace::testing {

int run_command(const std::string& command, std::string* output) {
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (p == nullptr) return -1;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) output->append(buf, n);
  int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

StudentSo compile_student_so(const std::string& c_source, bool wrap,
                             const std::vector<std::string>& extra_flags) {
  std::string dir_template = (std::filesystem::temp_directory_path() / "trace-so-XXXXXX").string();
  if (mkdtemp(dir_template.data()) == nullptr) return {"", "mkdtemp failed"};
  std::filesystem::path dir = dir_template;
  std::ofstream(dir / "student.c") << c_source;
  std::string cmd = std::string(GLGRADE_TEST_CC) + " -std=c99 -fuse-ld=lld -shared -fPIC";
  if (wrap) cmd += std::string(" -Wl,@") + GLGRADE_TEST_WRAP_RSP;
  for (const auto& f : extra_flags) cmd += " " + f;
  cmd += " " + (dir / "student.c").string() + " -o " + (dir / "student.so").string();
  StudentSo so;
  if (run_command(cmd, &so.log) == 0) so.path = (dir / "student.so").string();
  return so;
}

}  // namespace glgrade::trace::testing
