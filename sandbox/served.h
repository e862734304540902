// A box whose process serves one step after another: a fork server (docs/sandbox.md, "Served
// boxes").
//
// Starting a box and its process is most of a lab run's cost on this kind of machine (exec,
// ld.so relocating libLLVM, page faults, bubblewrap): a served box pays it once. Its server
// process, started like any step (Spec, Policy: bwrap, seccomp, cgroup, the slot's UID), reads
// one request line at a time on fd 0 and forks a child for it; the child is the step. Before it
// answers, the server makes the box as it was before the step: every other process of the box
// killed and reaped, its writable places emptied. Then it reports on fd kServedStatusFd:
//
//   done {"exited": bool, "code": N, "signal": N, "cpu_seconds": S, "maxrss_kb": K,
//         "clean": bool}
//
// The server never runs a step's code itself, so each child starts from the same pristine state,
// never from what an earlier step left; it is not dumpable, so no child can read or write its
// memory (/proc/<pid>/mem) or descriptors. The host counts each step's outputs under their caps,
// its CPU (the cgroup's usage since the request) and wall time, and kills the whole box on any
// breach; a box that died or said anything else is not used again, and serve() then answers
// nothing: the caller runs the step in a box of its own, where it gets the verdict it would
// always have got.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "sandbox/sandbox.h"

namespace glgrade::sandbox {

inline constexpr int kServedStatusFd = 4;

class ServedBox {
 public:
  virtual ~ServedBox() = default;
  // Writes `request` (one line, '\n' added) to the server and waits for the step it starts.
  // `limits`: the step's CPU and wall time (the box's own memory and task limits stay). Empty
  // when the box did not answer as a served box does; it is then gone.
  virtual std::optional<Result> serve(const std::string& request, const Limits& limits) = 0;
  // Whether it can take another request (none failed it, none is running).
  virtual bool usable() const = 0;
  virtual int served() const = 0;  // steps it has answered
};

// `spec`: the server's step, whose Spec::outputs are the steps' channels (fd 1, 2, ...); the
// status channel and the request pipe are added here. Launch failures, and an unsandboxed
// policy (the server's sweep would reach the host user's processes), give a box that is not
// usable.
std::unique_ptr<ServedBox> start_served(const Spec& spec, const Policy& policy);

}  // namespace glgrade::sandbox
