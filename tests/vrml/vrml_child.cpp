#include "vrml_child.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <stdexcept>

namespace vrmltest {

std::vector<const Message*> Result::of_type(const std::string& type) const {
  std::vector<const Message*> out;
  for (const Message& m : messages)
    if (m.type() == type) out.push_back(&m);
  return out;
}

const Message* Result::first(const std::string& type) const {
  for (const Message& m : messages)
    if (m.type() == type) return &m;
  return nullptr;
}

Submission::Submission() {
  std::string tmpl = (std::filesystem::temp_directory_path() / "vrml-test-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
  dir_ = tmpl;
}

Submission::~Submission() {
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

std::filesystem::path Submission::write(const std::string& name, const std::string& text) const {
  std::filesystem::path p = dir_ / name;
  FILE* f = std::fopen(p.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write " + p.string());
  std::fwrite(text.data(), 1, text.size(), f);
  std::fclose(f);
  return p;
}

namespace {

std::vector<uint8_t> read_all(int fd) {
  std::vector<uint8_t> data;
  uint8_t buf[65536];
  for (;;) {
    ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    data.insert(data.end(), buf, buf + n);
  }
  return data;
}

}  // namespace

Result run_vrml(const std::filesystem::path& dir, const std::string& scene,
                const std::string& script) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(126);
    dup2(fds[1], 3);  // dup2 clears close-on-exec on the copy
    int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, 2);
    std::vector<const char*> argv = {GLGRADE_VRML_EXE};
    if (!script.empty()) {
      argv.push_back("--script");
      argv.push_back(script.c_str());
    }
    argv.push_back(scene.c_str());
    argv.push_back(nullptr);
    execv(argv[0], const_cast<char* const*>(argv.data()));
    _exit(127);
  }
  close(fds[1]);
  std::vector<uint8_t> data = read_all(fds[0]);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);

  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  size_t at = 0;
  while (at < data.size()) {
    if (data.size() - at < 4) {
      r.stream_ok = false;
      break;
    }
    uint32_t len = data[at] | data[at + 1] << 8 | data[at + 2] << 16 |
                   static_cast<uint32_t>(data[at + 3]) << 24;
    at += 4;
    if (len > data.size() - at) {
      r.stream_ok = false;
      break;
    }
    Message m;
    m.header = nlohmann::json::parse(data.begin() + at, data.begin() + at + len);
    at += len;
    size_t bytes = m.header.value("payload_bytes", size_t{0});
    if (bytes > data.size() - at) {
      r.stream_ok = false;
      break;
    }
    m.payload.assign(data.begin() + at, data.begin() + at + bytes);
    at += bytes;
    r.messages.push_back(std::move(m));
  }
  return r;
}

std::array<int, 4> pixel(const Message& frame, int x, int y) {
  int w = frame.header.at("width");
  size_t i = (static_cast<size_t>(y) * w + x) * 4;
  return {frame.payload.at(i), frame.payload.at(i + 1), frame.payload.at(i + 2),
          frame.payload.at(i + 3)};
}

}  // namespace vrmltest
