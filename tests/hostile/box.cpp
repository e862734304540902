#include "box.h"

#include <dirent.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace glgrade::hostile {

Limits small_limits() {
  Limits l;
  l.cpu_seconds = 2;
  l.wall_seconds = 5;
  l.memory_bytes = 256ull << 20;
  l.processes = 32;
  l.file_bytes = 16ull << 20;
  l.open_files = 64;
  l.box_bytes = 32ull << 20;
  l.stack_bytes = 8ull << 20;
  return l;
}

Box::Box(int slot) : slot_(slot) {
  char tmpl[] = "/tmp/glgrade-hostile-XXXXXX";
  if (!::mkdtemp(tmpl)) throw std::runtime_error("mkdtemp");
  dir_ = tmpl;
  ::chmod(dir_.c_str(), 0755);
  // The compile step writes its output here as the slot's UID.
  (void)!::chown(dir_.c_str(), uid(), uid());
}

Box::~Box() {
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

unsigned Box::uid() const { return 61000u + static_cast<unsigned>(slot_); }

void Box::write(const std::string& name, const std::string& content) const {
  std::ofstream(dir_ + "/" + name, std::ios::binary) << content;
}

bool Box::host_file_exists(const std::string& name) const {
  struct stat st;
  return ::lstat((dir_ + "/" + name).c_str(), &st) == 0;
}

Result Box::compile_raw(const std::string& file, const std::vector<std::string>& extra,
                        const Limits& limits) const {
  sandbox::Spec s;
  s.argv = {"/usr/bin/gcc", "-O1", "-pthread", file};
  s.argv.insert(s.argv.end(), extra.begin(), extra.end());
  s.env = {"PATH=/usr/bin:/bin", "LANG=C"};
  s.binds = {{dir_, "/work", true}};
  s.cwd = "/work";
  s.limits = limits;
  s.outputs = {{1, 64 << 10}, {2, 64 << 10}};
  return sandbox::run(s, sandbox::Policy{sandbox::Isolation::sandboxed, slot_});
}

void Box::compile(const std::string& name, const std::string& source) const {
  write(name + ".c", source);
  Limits l;
  l.cpu_seconds = 20;
  l.wall_seconds = 30;
  Result r = compile_raw(name + ".c", {"-o", name}, l);
  if (r.verdict != sandbox::Verdict::ok) ADD_FAILURE() << "compile failed: " << describe(r);
}

Result Box::run(const std::string& name, const std::vector<std::string>& args,
                const Limits& limits, bool work_writable) const {
  sandbox::Spec s;
  s.argv = {"/work/" + name};
  s.argv.insert(s.argv.end(), args.begin(), args.end());
  s.env = {"PATH=/usr/bin:/bin"};
  s.binds = {{dir_, "/work", work_writable}};
  s.cwd = "/work";
  s.limits = limits;
  s.outputs = {{1, 64 << 10}, {2, 64 << 10}};
  return sandbox::run(s, sandbox::Policy{sandbox::Isolation::sandboxed, slot_});
}

namespace {
// Live processes only: a zombie waiting for the system's init to reap it runs nothing.
int count_live(unsigned uid) {
  int n = 0;
  DIR* d = ::opendir("/proc");
  while (dirent* e = ::readdir(d)) {
    if (e->d_name[0] < '0' || e->d_name[0] > '9') continue;
    std::ifstream in(std::string("/proc/") + e->d_name + "/status");
    std::string line;
    bool zombie = false;
    while (std::getline(in, line)) {
      if (line.rfind("State:", 0) == 0) zombie = line.find('Z') != std::string::npos ||
                                                line.find('X') != std::string::npos;
      if (line.rfind("Uid:", 0) == 0) {
        std::istringstream f(line.substr(4));
        unsigned real;
        if (f >> real && real == uid && !zombie) ++n;
        break;
      }
    }
  }
  ::closedir(d);
  return n;
}
}  // namespace

int processes_of_uid(unsigned uid) {
  // A task killed a moment ago may still be on its way out: allow it 200 ms.
  int n = count_live(uid);
  for (int i = 0; i < 20 && n > 0; ++i) {
    ::usleep(10000);
    n = count_live(uid);
  }
  return n;
}

std::string describe(const Result& r) {
  std::ostringstream o;
  o << sandbox::to_string(r.verdict) << " exit=" << r.exit_code << " signal=" << r.signal << " ("
    << r.detail << ") cpu=" << r.cpu_seconds << " wall=" << r.wall_seconds
    << " peak=" << (r.peak_memory_bytes >> 20) << "MiB tasks=" << r.peak_tasks;
  for (size_t i = 0; i < r.outputs.size(); ++i) {
    o << "\n[" << i << (r.outputs[i].truncated ? " truncated" : "") << "] "
      << r.outputs[i].data.substr(0, 1500);
  }
  return o.str();
}

}  // namespace glgrade::hostile
