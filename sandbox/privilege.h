// What the host needs to start boxes: switching to a slot UID. Root has it; so does a service
// user given CAP_SETUID + CAP_SETGID (+ CAP_KILL to stop a slot's tasks), as in docker/ where
// `glgrade serve` runs as the user `glgrade` with only those capabilities.
#pragma once

#include <string>

namespace glgrade::sandbox {

// True when this process can setresuid/setresgid/setgroups to a slot UID: euid 0, or
// CAP_SETUID and CAP_SETGID in its effective set.
bool can_switch_uid();

// Why not, for check_available()'s message ("" when it can).
std::string why_cannot_switch_uid();

// In a forked child, after the UID switch: empties the ambient, effective, permitted and
// inheritable sets. The kernel does this itself only when a UID was 0 before the switch; a
// capable non-root host would otherwise hand its capabilities to bwrap. Raw syscalls only
// (it runs between fork and exec). Returns 0 or an errno.
int drop_all_capabilities();

}  // namespace glgrade::sandbox
