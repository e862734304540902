// Each call the seccomp filter denies, attempted for real: the verdict must be
// security_violation (a filter that merely returned an error would leave the program running).
#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>

#include "box.h"

namespace glgrade::hostile {
namespace {

using sandbox::Verdict;

const char* kAttempt = R"(
#define _GNU_SOURCE
#include <fcntl.h>
#include <linux/bpf.h>
#include <linux/perf_event.h>
#include <sched.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/mount.h>
#include <sys/ptrace.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <sys/uio.h>
#include <sys/wait.h>
#include <unistd.h>
static int child(void* p) { return 0; }
int main(int argc, char** argv) {
  const char* w = argv[1];
  printf("attempting %s\n", w);
  fflush(stdout);
  long rc = 0;
  char buf[16];
  struct iovec l = {buf, 1}, r = {buf, 1};
  if (!strcmp(w, "ptrace")) rc = ptrace(PTRACE_TRACEME, 0, 0, 0);
  else if (!strcmp(w, "ptrace_attach")) rc = ptrace(PTRACE_ATTACH, 1, 0, 0);
  else if (!strcmp(w, "process_vm_readv")) rc = process_vm_readv(1, &l, 1, &r, 1, 0);
  else if (!strcmp(w, "process_vm_writev")) rc = process_vm_writev(1, &l, 1, &r, 1, 0);
  else if (!strcmp(w, "mount")) rc = mount("none", "/tmp", "tmpfs", 0, 0);
  else if (!strcmp(w, "umount")) rc = umount2("/tmp", MNT_DETACH);
  else if (!strcmp(w, "unshare")) rc = unshare(CLONE_NEWUSER);
  else if (!strcmp(w, "setns")) rc = setns(open("/proc/self/ns/net", O_RDONLY), 0);
  else if (!strcmp(w, "bpf")) { union bpf_attr a; memset(&a, 0, sizeof a); rc = syscall(SYS_bpf, BPF_MAP_CREATE, &a, sizeof a); }
  else if (!strcmp(w, "perf_event_open")) { struct perf_event_attr a; memset(&a, 0, sizeof a); a.size = sizeof a; rc = syscall(SYS_perf_event_open, &a, 0, -1, -1, 0); }
  else if (!strcmp(w, "io_uring")) { char p[120] = {0}; rc = syscall(SYS_io_uring_setup, 4, p); }
  else if (!strcmp(w, "keyctl")) rc = syscall(SYS_keyctl, 0, 0, 0, 0, 0);
  else if (!strcmp(w, "userfaultfd")) rc = syscall(SYS_userfaultfd, 0);
  else if (!strcmp(w, "init_module")) rc = syscall(SYS_init_module, buf, 1, "");
  else if (!strcmp(w, "TIOCSTI")) { char c = 'x'; rc = ioctl(open("/dev/tty", O_RDWR), TIOCSTI, &c); if (rc) rc = ioctl(0, TIOCSTI, &c); }
  else if (!strcmp(w, "clone_newuser")) { static char stack[65536]; rc = clone(child, stack + sizeof stack, CLONE_NEWUSER | SIGCHLD, 0); }
  else if (!strcmp(w, "clone_newnet")) { static char stack[65536]; rc = clone(child, stack + sizeof stack, CLONE_NEWNET | SIGCHLD, 0); }
  else if (!strcmp(w, "socket_netlink")) rc = socket(16 /* AF_NETLINK */, SOCK_RAW, 0);
  else if (!strcmp(w, "socket_inet6")) rc = socket(10 /* AF_INET6 */, SOCK_STREAM, 0);
  else return 2;
  printf("survived rc=%ld\n", rc);
  return 0;
})";

const char* const kDeniedCalls[] = {
    "ptrace", "ptrace_attach", "process_vm_readv", "process_vm_writev", "mount", "umount",
    "unshare", "setns", "bpf", "perf_event_open", "io_uring", "keyctl", "userfaultfd",
    "init_module", "TIOCSTI", "clone_newuser", "clone_newnet", "socket_netlink", "socket_inet6"};

class DeniedSyscall : public testing::TestWithParam<const char*> {};

TEST_P(DeniedSyscall, IsASecurityViolation) {
  // One slot per call, so that cases running in parallel do not see each other's processes.
  int index = static_cast<int>(std::find(std::begin(kDeniedCalls), std::end(kDeniedCalls),
                                         GetParam()) - std::begin(kDeniedCalls));
  Box box(200 + index);
  box.compile("attempt", kAttempt);
  Result r = box.run("attempt", {GetParam()});
  EXPECT_EQ(r.verdict, Verdict::security_violation) << describe(r);
  EXPECT_EQ(r.outputs[0].data, std::string("attempting ") + GetParam() + "\n") << describe(r);
  EXPECT_EQ(processes_of_uid(box.uid()), 0);
}

INSTANTIATE_TEST_SUITE_P(Hostile, DeniedSyscall, testing::ValuesIn(kDeniedCalls));

// The other side of the threshold: what a lab program, the compiler and Mesa do use.
TEST(Hostile, AllowedCallsStillWork) {
  Box box(131);
  box.compile("fine", R"(
#include <pthread.h>
#include <stdio.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>
static void* work(void* p) { return p; }
int main() {
  pthread_t t;
  int ok = pthread_create(&t, 0, work, 0) == 0 && pthread_join(t, 0) == 0;
  int sv[2];
  ok = ok && socketpair(AF_UNIX, SOCK_STREAM, 0, sv) == 0;
  void* code = mmap(0, 4096, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ok = ok && mprotect(code, 4096, PROT_READ | PROT_EXEC) == 0;  /* llvmpipe's JIT does this */
  pid_t p = fork();
  if (p == 0) _exit(0);
  ok = ok && waitpid(p, 0, 0) == p;
  printf(ok ? "fine\n" : "broken\n");
  return !ok;
})");
  Result r = box.run("fine");
  EXPECT_EQ(r.verdict, Verdict::ok) << describe(r);
  EXPECT_EQ(r.outputs[0].data, "fine\n");
}

}  // namespace
}  // namespace glgrade::hostile
