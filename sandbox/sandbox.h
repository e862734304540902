// Launching one untrusted step (compile, link, run) and accounting for it.
//
// The caller describes the step in a Spec; start() launches it (inside bubblewrap + seccomp by
// default, or as a plain child with rlimits when the policy says so), and Process::wait() collects
// every output channel under its cap and returns a Result with a Verdict. The host never opens a
// path inside the box on the child's behalf: outputs come through pipes.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace glgrade::sandbox {

enum class Verdict {
  ok,                  // exited with status 0
  runtime_error,       // non-zero exit or killed by a signal (see exit_code / signal)
  time_limit,          // CPU or wall limit (see detail)
  memory_limit,
  output_limit,        // a capped channel overflowed, or the file-size limit was hit
  security_violation,  // a denied system call
  internal_error,      // the sandbox itself failed: never the program's fault
};
const char* to_string(Verdict v);

struct Limits {
  double cpu_seconds = 10;
  double wall_seconds = 20;
  uint64_t memory_bytes = 512ull << 20;  // address-space/cgroup memory
  int processes = 64;                    // tasks (threads count) for the slot's UID
  uint64_t file_bytes = 64ull << 20;     // RLIMIT_FSIZE
  int open_files = 128;
  uint64_t box_bytes = 256ull << 20;     // size of the tmpfs that holds writable files
  uint64_t stack_bytes = 64ull << 20;    // RLIMIT_STACK (added by the sandbox)
  // The step's share of a busy CPU against the host's other work, as cgroup v2's cpu.weight
  // (100: as much as any other; v1: cpu.shares = weight * 1024 / 100). Where the cpu
  // controller cannot be used the step runs at the host's own priority.
  int cpu_weight = 100;
};

// A host path made visible inside the box.
struct Bind {
  std::string host_path;
  std::string box_path;
  bool writable = false;
  // A folder closed to the host's other users (mode 0700: a submission's work folder): the
  // box's UID is given access to it by an ACL entry as the box starts (sandbox/access.h).
  bool private_folder = false;
};

// llvmpipe's compiled shaders, kept between boxes (sandbox/shader_cache.h, docs/sandbox.md).
// Mesa stores the machine code of each shader variant in a single-file database (Fossilize's
// format: append-only, every entry checksummed); a run that finds its variants there skips LLVM.
//   off    nothing is kept or shared (MESA_SHADER_CACHE_DISABLE), the default;
//   read   the database in host_dir is bound read-only and consulted; what the run compiles
//          beyond it stays in the box's tmpfs and goes with it;
//   write  host_dir is bound writable and the run adds to it. Whatever a run writes there, later
//          runs execute: only for programs they may trust (the installation's references).
struct ShaderCache {
  enum class Mode { off, read, write };
  Mode mode = Mode::off;
  std::string host_dir;
  bool operator==(const ShaderCache& o) const {  // every "off" is the same, whatever the folder
    return mode == o.mode && (mode == Mode::off || host_dir == o.host_dir);
  }
};

// An output pipe from the child: child_fd inside, collected up to cap_bytes on the host.
struct Channel {
  int child_fd = 1;
  size_t cap_bytes = 1 << 20;
};

struct Spec {
  std::vector<std::string> argv;  // argv[0] is a path inside the box (or absolute on the host
                                  // for unsandboxed runs)
  std::vector<std::string> env;   // the complete environment, "K=V"; nothing is inherited
  std::vector<Bind> binds;        // extra binds (the work dir, the runtime, fonts...)
  std::string cwd = "/";
  Limits limits;
  std::vector<Channel> outputs = {{1, 1 << 20}, {2, 1 << 20}};
  bool stdin_pipe = false;        // if true, Process::stdin_fd() is the write end of fd 0
  ShaderCache shader_cache;       // sandboxed steps only: an unsandboxed one keeps none
};

struct Output {
  std::string data;
  bool truncated = false;
};

struct Result {
  Verdict verdict = Verdict::internal_error;
  int exit_code = -1;  // when exited
  int signal = 0;      // when killed by a signal
  std::string detail;  // human-readable reason ("wall time 20.0 s exceeded", "SIGSEGV", ...)
  double cpu_seconds = 0, wall_seconds = 0;
  uint64_t peak_memory_bytes = 0;
  std::string memory_accounting;  // "cgroup2", "cgroup1", "rlimit"
  std::vector<Output> outputs;    // in the order of Spec::outputs
  // Added by the sandbox:
  int peak_tasks = 0;      // most processes+threads alive at once (pids cgroup), 0 if unknown
  std::string isolation;   // "bubblewrap+seccomp" or "none (UNSAFE)"
};

enum class Isolation { sandboxed, unsafe_none };

struct Policy {
  Isolation isolation = Isolation::sandboxed;
  int slot = 0;  // concurrent slot: selects the dedicated UID
};

class Process {
 public:
  virtual ~Process() = default;
  virtual int stdin_fd() = 0;  // -1 unless Spec::stdin_pipe; write the child's input there
  // Sends EOF: closes stdin_fd() once. Never ::close(stdin_fd()) yourself: the Process closes it
  // again when it goes, and in a threaded host that second close takes another run's pipe.
  virtual void close_stdin() = 0;
  virtual Result wait() = 0;   // blocks; collects outputs and enforces wall time
  // Wall time counts from now (before wait()): a runner started ahead of time, waiting in a
  // pool, is timed from when it is given its program. CPU time is never reset.
  virtual void restart_wall_clock() = 0;
  // Lowers the CPU limit of a step already started (a pooled runner given a program with a
  // tighter budget than the pool's), counting what it has used so far. Enforced by the cgroup
  // watch; under the rlimit fallback the limit the step started with stays the bound.
  virtual void lower_cpu_limit(double seconds) = 0;
};

// Writes all of `data` to a step's input (Process::stdin_fd(), a served box's requests) or any
// other descriptor, retrying short and interrupted writes: the step may be gone, so a broken pipe
// is a false return, never SIGPIPE in the host.
bool write_to_step(int fd, const std::string& data);

// Launches the step; an unusable sandbox yields a Process whose wait() reports internal_error
// with what is missing (never a silent unsandboxed run).
std::unique_ptr<Process> start(const Spec& spec, const Policy& policy);

// Convenience: start + wait.
Result run(const Spec& spec, const Policy& policy);

// Empty when the machine can run sandboxed steps, else what is missing (for error messages).
// Blocks until the probe (a throw-away box, ~30 ms) has finished; start_availability_probe()
// starts it in the background, as the first sandboxed start() does.
std::string check_available();
void start_availability_probe();

}  // namespace glgrade::sandbox
