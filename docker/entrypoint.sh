#!/bin/sh
# The image's entrypoint for `glgrade serve` and `glgrade worker` (docker/README.md, "Why these
# flags"). It starts as root for three things only, then becomes the service user `glgrade`
# holding CAP_SETUID + CAP_SETGID (to switch to the sandbox's slot UIDs, docs/sandbox.md) and
# CAP_KILL (to stop a slot's tasks), with no_new_privs and nothing else in its bounding set:
#   1. the cgroup hierarchies the container got, made writable (a container mounts them
#      read-only; remounting needs CAP_SYS_ADMIN, which the service never holds) and given to
#      the service user, who makes one group per sandboxed step under them;
#   2. a cgroup namespace, so that /proc/self/cgroup says "/" where those mounts are rooted
#      (podman on a cgroup v1 host shares the host's cgroup namespace by default);
#   3. the data folder (a volume, root's when new) given to the service user.
# What cannot be done is said on stderr; the sandbox then reports how it accounts memory
# ("rlimit" without cgroups) in every run.json, it never runs a step unboxed.
set -eu
user=glgrade
warn() { echo "glgrade-entrypoint: WARNING: $*" >&2; }

if [ "$(stat -fc %T /sys/fs/cgroup)" = cgroup2fs ]; then
  groups=/sys/fs/cgroup
else
  # cpu carries the steps' CPU weight (sandbox::Limits::cpu_weight). Where cpu and cpuacct
  # share one hierarchy ("cpu,cpuacct", both names links to it) it is given once.
  groups=""
  for c in memory pids cpuacct cpu; do
    [ -e "/sys/fs/cgroup/$c" ] || { warn "/sys/fs/cgroup/$c is missing: no per-step cgroup there"; continue; }
    g=$(readlink -f "/sys/fs/cgroup/$c")
    case " $groups " in *" $g "*) ;; *) groups="$groups $g" ;; esac
  done
fi
for g in $groups; do
  [ -d "$g" ] || { warn "$g is missing: no per-step cgroup there"; continue; }
  case ",$(findmnt -no OPTIONS "$g")," in
    *,ro,*) if ! mount -o remount,rw,bind "$g" 2>/dev/null; then
      warn "$g is read-only and cannot be remounted (needs --cap-add SYS_ADMIN):" \
        "steps get rlimits instead of cgroups"
      continue
    fi ;;
  esac
  err=$(chown "$user" "$g" 2>&1) || warn "cannot give $g to $user: $err"
  if [ "$g" = /sys/fs/cgroup ]; then
    # cgroup v2: the service enables controllers for its children here (untested: this
    # machine is cgroup v1, see docker/README.md).
    chown "$user" "$g/cgroup.procs" "$g/cgroup.subtree_control" 2>/dev/null || true
  fi
done

data=${GLGRADE_DATA:-/var/lib/glgrade}
mkdir -p "$data" && chown "$user:$user" "$data"

cgns=""
if unshare --cgroup true 2>/dev/null; then cgns="unshare --cgroup"; else
  grep -q '^[0-9]*:[^:]*memory[^:]*:/$' /proc/self/cgroup ||
    warn "no cgroup namespace of its own (needs SYS_ADMIN or --cgroupns=private)"
fi
caps=+setuid,+setgid,+kill
exec $cgns setpriv --reuid="$user" --regid="$user" --init-groups \
  --inh-caps=-all,$caps --ambient-caps=-all,$caps --bounding-set=-all,$caps --no-new-privs \
  -- env HOME=/var/lib/glgrade /opt/glgrade/build/glgrade "$@"
