// A non-root host with CAP_SETUID + CAP_SETGID + CAP_KILL (the container's service user, see
// docker/) can start boxes, and hands none of its capabilities to bwrap or the step.
#include "sandbox/privilege.h"

#include <gtest/gtest.h>
#include <linux/capability.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <functional>

#include "sandbox/chain.h"
#include "sandbox/sandbox.h"

namespace glgrade::sandbox {
namespace {

constexpr uid_t kServiceUid = 990;

// Becomes kServiceUid keeping exactly `caps`, ambient too (as `setpriv --ambient-caps` does in
// docker/entrypoint.sh, so that they survive the exec of glgrade; and of bwrap, unless dropped).
bool become_service_user(std::initializer_list<int> caps) {
  if (::prctl(PR_SET_KEEPCAPS, 1, 0, 0, 0) != 0) return false;
  if (::setresgid(kServiceUid, kServiceUid, kServiceUid) != 0) return false;
  if (::setresuid(kServiceUid, kServiceUid, kServiceUid) != 0) return false;
  __user_cap_header_struct hdr{_LINUX_CAPABILITY_VERSION_3, 0};
  __user_cap_data_struct data[_LINUX_CAPABILITY_U32S_3] = {};
  for (int c : caps) {
    data[CAP_TO_INDEX(c)].effective |= CAP_TO_MASK(c);
    data[CAP_TO_INDEX(c)].permitted |= CAP_TO_MASK(c);
    data[CAP_TO_INDEX(c)].inheritable |= CAP_TO_MASK(c);
  }
  if (::syscall(SYS_capset, &hdr, data) != 0) return false;
  for (int c : caps) {
    if (::prctl(PR_CAP_AMBIENT, PR_CAP_AMBIENT_RAISE, c, 0, 0) != 0) return false;
  }
  return true;
}

// Runs `body` in a forked child (the UID change is for good); its exit code, or -1.
int in_child(const std::function<int()>& body) {
  pid_t pid = ::fork();
  if (pid == 0) ::_exit(body());
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

Spec caps_of_the_step() {
  Spec s;
  s.argv = {"/bin/sh", "-c", "grep -E '^Cap(Inh|Prm|Eff|Amb)' /proc/self/status; id -u"};
  s.env = {"PATH=/usr/bin:/bin"};
  s.limits.wall_seconds = 10;
  s.outputs = {{1, 4096}, {2, 4096}};
  return s;
}

TEST(Privilege, RootCanSwitchUid) {
  if (::geteuid() != 0) GTEST_SKIP() << "the sandbox tests run as root";
  EXPECT_TRUE(can_switch_uid());
  EXPECT_EQ(why_cannot_switch_uid(), "");
}

TEST(Privilege, ServiceUserWithSetuidSetgidKillRunsABoxThatHoldsNoCapability) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to become the service user";
  int rc = in_child([] {
    if (!become_service_user({CAP_SETUID, CAP_SETGID, CAP_KILL})) return 10;
    if (!can_switch_uid()) return 11;
    Result r = run(caps_of_the_step(), Policy{Isolation::sandboxed, 171});
    if (r.verdict != Verdict::ok) {
      std::fprintf(stderr, "verdict %s: %s\n%s\n", to_string(r.verdict), r.detail.c_str(),
                   r.outputs[1].data.c_str());
      return 12;
    }
    const std::string& out = r.outputs[0].data;
    for (const char* set : {"CapInh", "CapPrm", "CapEff", "CapAmb"}) {
      if (out.find(std::string(set) + ":\t0000000000000000") == std::string::npos) {
        std::fprintf(stderr, "%s not empty in the box:\n%s", set, out.c_str());
        return 13;
      }
    }
    return out.find(std::to_string(kSlotUidBase + 171)) == std::string::npos ? 14 : 0;
  });
  EXPECT_EQ(rc, 0);
}

TEST(Privilege, ServiceUserWithoutCapabilitiesIsAGraderFaultNotTheProgramsAndRunsNothing) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to become the service user";
  int rc = in_child([] {
    if (!become_service_user({})) return 10;
    if (can_switch_uid()) return 11;
    if (why_cannot_switch_uid().find("CAP_SETUID") == std::string::npos) return 12;
    Result r = run(caps_of_the_step(), Policy{Isolation::sandboxed, 171});
    if (r.verdict != Verdict::internal_error) return 13;
    return r.outputs.empty() || r.outputs[0].data.empty() ? 0 : 14;
  });
  EXPECT_EQ(rc, 0);
}

}  // namespace
}  // namespace glgrade::sandbox
