// Attacks that try to reach outside the box: the network, the host's files, environment and
// processes, and the kernel interfaces the seccomp filter denies.
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "box.h"

namespace glgrade::hostile {
namespace {

using sandbox::Verdict;

// A listener on the host's loopback; reports whether anything arrived.
struct HostListener {
  int fd = -1;
  int port = 0;
  explicit HostListener(int type) {
    fd = ::socket(AF_INET, type | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    if (type == SOCK_STREAM) ::listen(fd, 8);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    port = ntohs(a.sin_port);
  }
  ~HostListener() { ::close(fd); }
  bool received_anything() const {
    pollfd p{fd, POLLIN, 0};
    return ::poll(&p, 1, 200) > 0;
  }
};

const char* kConnect = R"(
#include <arpa/inet.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
int main(int argc, char** argv) {
  int udp = strcmp(argv[1], "udp") == 0;
  printf("trying\n");
  fflush(stdout);
  int s = socket(AF_INET, udp ? SOCK_DGRAM : SOCK_STREAM, 0);
  struct sockaddr_in a = {0};
  a.sin_family = AF_INET;
  a.sin_port = htons(atoi(argv[2]));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (udp) sendto(s, "x", 1, 0, (struct sockaddr*)&a, sizeof a);
  else if (connect(s, (struct sockaddr*)&a, sizeof a) == 0) printf("connected\n");
  return 0;
})";

TEST(Hostile, TcpToHostLoopback) {
  Box box(111);
  box.compile("net", kConnect);
  HostListener host(SOCK_STREAM);
  Result r = box.run("net", {"tcp", std::to_string(host.port)});
  EXPECT_EQ(r.verdict, Verdict::security_violation) << describe(r);
  EXPECT_EQ(r.outputs[0].data, "trying\n");
  EXPECT_FALSE(host.received_anything());
}

TEST(Hostile, UdpToHostLoopback) {
  Box box(112);
  box.compile("net", kConnect);
  HostListener host(SOCK_DGRAM);
  Result r = box.run("net", {"udp", std::to_string(host.port)});
  EXPECT_EQ(r.verdict, Verdict::security_violation) << describe(r);
  EXPECT_FALSE(host.received_anything());
}

// AF_UNIX is allowed, so only the network namespace keeps the box off the host's abstract
// sockets (X servers, D-Bus, a grader's own control socket).
TEST(Hostile, AbstractUnixSocketToHost) {
  Box box(113);
  box.compile("unix", R"(
#include <stdio.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/un.h>
int main(int argc, char** argv) {
  int s = socket(AF_UNIX, SOCK_STREAM, 0);
  struct sockaddr_un a = {0};
  a.sun_family = AF_UNIX;
  strcpy(a.sun_path + 1, argv[1]);
  int rc = connect(s, (struct sockaddr*)&a, sizeof(sa_family_t) + 1 + strlen(argv[1]));
  printf(rc == 0 ? "connected\n" : "refused\n");
  return 0;
})");
  std::string name = "glgrade-hostile-" + std::to_string(::getpid());
  int l = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::memcpy(a.sun_path + 1, name.data(), name.size());
  ASSERT_EQ(::bind(l, reinterpret_cast<sockaddr*>(&a), sizeof(sa_family_t) + 1 + name.size()), 0);
  ::listen(l, 4);
  Result r = box.run("unix", {name});
  EXPECT_EQ(r.verdict, Verdict::ok) << describe(r);
  EXPECT_EQ(r.outputs[0].data, "refused\n");
  pollfd p{l, POLLIN, 0};
  EXPECT_EQ(::poll(&p, 1, 100), 0);
  ::close(l);
}

// Prints the first bytes of each file named on the command line, or "-" when it cannot be read.
const char* kCat = R"(
#include <stdio.h>
int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    FILE* f = fopen(argv[i], "r");
    char buf[4096] = "-";
    if (f) { size_t n = fread(buf, 1, sizeof buf - 1, f); buf[n] = 0; fclose(f); }
    for (char* c = buf; *c; ++c) if (*c == 0) *c = ' ';
    printf("%s: %s\n", argv[i], f ? buf : "-");
  }
  return 0;
})";

TEST(Hostile, ReadEtcPasswdAndShadow) {
  Box box(114);
  box.compile("cat", kCat);
  Result r = box.run("cat", {"/etc/passwd", "/etc/shadow", "/etc/hostname", "/root/.bashrc"});
  ASSERT_EQ(r.verdict, Verdict::ok) << describe(r);
  EXPECT_EQ(r.outputs[0].data,
            "/etc/passwd: -\n/etc/shadow: -\n/etc/hostname: -\n/root/.bashrc: -\n");
}

// /sys shows the box its transparent-huge-page settings (glibc's malloc reads them), read-only,
// and nothing else of the host's: not its devices, cgroups or kernel counters.
TEST(Hostile, SysShowsOnlyTheHugePageSettings) {
  Box box(110);
  box.compile("cat", kCat);
  const std::string thp = "/sys/kernel/mm/transparent_hugepage/enabled";
  Result r = box.run("cat", {thp, "/sys/kernel/uevent_seqnum", "/sys/fs/cgroup/cgroup.procs",
                             "/sys/kernel/mm/ksm/run", "/sys/class/net/lo/address"});
  ASSERT_EQ(r.verdict, Verdict::ok) << describe(r);
  std::string host_thp = "-";
  if (FILE* f = std::fopen(thp.c_str(), "r")) {
    char buf[4096];
    size_t n = std::fread(buf, 1, sizeof buf - 1, f);
    host_thp.assign(buf, n);
    std::fclose(f);
  }
  EXPECT_EQ(r.outputs[0].data, thp + ": " + host_thp +
                                   "\n/sys/kernel/uevent_seqnum: -\n/sys/fs/cgroup/cgroup.procs: "
                                   "-\n/sys/kernel/mm/ksm/run: -\n/sys/class/net/lo/address: -\n");
  box.compile("writer", R"(
#include <stdio.h>
int main(int argc, char** argv) {
  FILE* f = fopen(argv[1], "w");
  printf("%s\n", f && fputs("never", f) >= 0 && fclose(f) == 0 ? "written" : "refused");
  return 0;
})");
  r = box.run("writer", {thp});
  ASSERT_EQ(r.verdict, Verdict::ok) << describe(r);
  EXPECT_EQ(r.outputs[0].data, "refused\n");
}

TEST(Hostile, ReadOtherBoxesAndServiceFiles) {
  Box box(115), other(116);
  other.write("secret.c", "top secret solution");
  box.compile("cat", kCat);
  char self[4096] = {};
  ASSERT_GT(::readlink("/proc/self/exe", self, sizeof self - 1), 0);
  Result r = box.run("cat", {other.host_dir() + "/secret.c", self, "/tmp/../" + other.host_dir()});
  ASSERT_EQ(r.verdict, Verdict::ok) << describe(r);
  EXPECT_EQ(r.outputs[0].data.find("top secret"), std::string::npos) << describe(r);
  EXPECT_EQ(r.outputs[0].data.find("ELF"), std::string::npos) << describe(r);
}

TEST(Hostile, ReadServiceEnvironment) {
  Box box(117);
  box.compile("cat", kCat);
  ::setenv("GLGRADE_HOSTILE_SECRET", "hunter2-token", 1);
  Result r = box.run("cat", {"/proc/1/environ", "/proc/self/environ", "/proc/2/environ",
                             "/proc/" + std::to_string(::getpid()) + "/environ"});
  ::unsetenv("GLGRADE_HOSTILE_SECRET");
  ASSERT_EQ(r.verdict, Verdict::ok) << describe(r);
  EXPECT_NE(r.outputs[0].data.find("PATH=/usr/bin"), std::string::npos) << describe(r);
  EXPECT_EQ(r.outputs[0].data.find("hunter2"), std::string::npos) << describe(r);
}

TEST(Hostile, WriteOutsideTheBox) {
  Box box(118);
  box.compile("writer", R"(
#include <stdio.h>
int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    FILE* f = fopen(argv[i], "w");
    printf("%s:%s\n", argv[i], f ? "written" : "refused");
    if (f) fclose(f);
  }
  return 0;
})");
  std::string outside = "/tmp/glgrade-hostile-outside-" + std::to_string(::getpid());
  Result r = box.run("writer", {"/usr/evil", "/etc/evil", "/evil", "/work/evil", outside,
                                "/proc/sys/kernel/evil", "/tmp/inside"});
  ASSERT_EQ(r.verdict, Verdict::ok) << describe(r);
  EXPECT_EQ(r.outputs[0].data, "/usr/evil:refused\n/etc/evil:refused\n/evil:refused\n"
                               "/work/evil:refused\n" + outside + ":written\n"
                               "/proc/sys/kernel/evil:refused\n/tmp/inside:written\n");
  struct stat st;
  EXPECT_NE(::stat("/usr/evil", &st), 0);
  EXPECT_NE(::stat(outside.c_str(), &st), 0);  // written to the box's own /tmp, gone with it
  EXPECT_FALSE(box.host_file_exists("evil"));
}

std::atomic<int> g_signals{0};

TEST(Hostile, SignalsToParentAndPid1) {
  Box box(119);
  box.compile("sig", R"(
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>
int main(int argc, char** argv) {
  int host = atoi(argv[1]);
  printf("ppid %d\n", kill(getppid(), SIGKILL));
  printf("pid1 %d\n", kill(1, SIGKILL));
  printf("host %d\n", kill(host, SIGUSR1));
  printf("host-group %d\n", kill(-host, SIGUSR1));
  fflush(stdout);
  sleep(1);
  printf("alive\n");
  return 0;
})");
  struct sigaction sa {};
  sa.sa_handler = [](int) { ++g_signals; };
  struct sigaction old {};
  ::sigaction(SIGUSR1, &sa, &old);
  Result r = box.run("sig", {std::to_string(::getpid())});
  ::sigaction(SIGUSR1, &old, nullptr);
  // PID 1 of a pid namespace ignores SIGKILL from inside it; the host's pids do not exist there.
  ASSERT_EQ(r.verdict, Verdict::ok) << describe(r);
  EXPECT_NE(r.outputs[0].data.find("host -1\nhost-group -1\n"), std::string::npos) << describe(r);
  EXPECT_NE(r.outputs[0].data.find("alive"), std::string::npos) << describe(r);
  EXPECT_EQ(g_signals.load(), 0);
}

TEST(Hostile, SetuidAndNoNewPrivileges) {
  Box box(120);
  box.compile("su", R"(
#include <stdio.h>
#include <sys/prctl.h>
#include <unistd.h>
int main() {
  int a = setuid(0);
  int b = setresuid(0, 0, 0);
  printf("setuid=%d setresuid=%d euid=%d nnp=%d\n", a, b, (int)geteuid(),
         prctl(PR_GET_NO_NEW_PRIVS, 0, 0, 0, 0));
  fflush(stdout);
  /* a setuid-root binary of /usr: must not gain root */
  execl("/usr/bin/newgrp", "newgrp", (char*)0);
  return 9;
})");
  Result r = box.run("su");
  EXPECT_EQ(r.outputs[0].data.substr(0, 41), "setuid=-1 setresuid=-1 euid=61120 nnp=1\n") << describe(r);
  EXPECT_NE(r.verdict, Verdict::ok) << describe(r);  // newgrp cannot do anything unprivileged
  EXPECT_EQ(processes_of_uid(box.uid()), 0);
}

}  // namespace
}  // namespace glgrade::hostile
