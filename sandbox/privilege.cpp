#include "sandbox/privilege.h"

#include <linux/capability.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>

namespace glgrade::sandbox {

namespace {

bool effective(int cap) {
  __user_cap_header_struct hdr{_LINUX_CAPABILITY_VERSION_3, 0};
  __user_cap_data_struct data[_LINUX_CAPABILITY_U32S_3] = {};
  if (::syscall(SYS_capget, &hdr, data) != 0) return false;
  return (data[CAP_TO_INDEX(cap)].effective & CAP_TO_MASK(cap)) != 0;
}

}  // namespace

bool can_switch_uid() {
  return ::geteuid() == 0 || (effective(CAP_SETUID) && effective(CAP_SETGID));
}

std::string why_cannot_switch_uid() {
  if (can_switch_uid()) return {};
  return "the sandbox runs each slot as its own UID and needs root, or CAP_SETUID and "
         "CAP_SETGID, to switch to it (running as uid " +
         std::to_string(::geteuid()) + " without them)";
}

int drop_all_capabilities() {
  if (::prctl(PR_CAP_AMBIENT, PR_CAP_AMBIENT_CLEAR_ALL, 0, 0, 0) != 0 && errno != EINVAL) {
    return errno;
  }
  __user_cap_header_struct hdr{_LINUX_CAPABILITY_VERSION_3, 0};
  __user_cap_data_struct data[_LINUX_CAPABILITY_U32S_3] = {};
  if (::syscall(SYS_capset, &hdr, data) != 0) return errno;
  return 0;
}

}  // namespace glgrade::sandbox
