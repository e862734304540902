// `glgrade pool`: a per-user daemon that keeps runners warm (harness/run/pool.h) between
// command-line runs, so that `glgrade run` does not pay process start-up, libLLVM's
// relocation and the OSMesa context each time (~75 ms of a ~165 ms run here).
//
// The first `glgrade run` finds no daemon, runs in-process, then starts one in the background;
// later runs hand their options to it over a Unix socket only this user can open, and get
// run.json back (the daemon reads the same files and writes the same PNGs the command would).
// It leaves after --idle-seconds without a request, or when a run of another build of glgrade
// asks (identity() differs), and never serves another user (SO_PEERCRED).
// GLGRADE_POOL=off or --no-pool keeps a run in-process and starts nothing.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "commands.h"
#include "run/run.h"

namespace glgrade::cli::pool {

// GLGRADE_POOL_SOCKET, else $XDG_RUNTIME_DIR/glgrade/pool.sock, else /tmp/glgrade-UID/pool.sock.
std::string socket_path();

// What a client and a daemon must share to give the same results: glgrade's own files (by
// path, size and modification time) and where it finds its runtime.
std::string identity(const run::Install& in);

// Runs `o` in the daemon; nullopt when there is no usable daemon (the caller runs in-process).
// Throws run::InputError when the daemon found the input bad.
std::optional<nlohmann::json> run_in_daemon(const run::Options& o);

// Starts `glgrade pool serve` detached from this process (its own session, no terminal).
void spawn_daemon(sandbox::Isolation isolation);

// glgrade pool serve [--idle-seconds N] [--isolation sandboxed|none] [--ready-fd FD]
//             | stop | status
Command add_pool_command(CLI::App& app);

}  // namespace glgrade::cli::pool
