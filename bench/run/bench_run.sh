#!/usr/bin/env bash
# glgrade run of lab 2's patrat.c with three captures, against a plain `gcc -c` of the same file
# against the system GL headers (<GL/gl.h> with <GL/glext.h>, <GL/glu.h>; glgrade's small
# glos.h, windows.h and GL/glaux.h, which the file needs and the system lacks), measured
# interleaved in one run, wall time from bash's EPOCHREALTIME (no `date` process per sample).
# Four ways of running it:
#   pooled     the default once a `glgrade pool` daemon runs (started by the first run): a warm
#              runner in its box, tcc compiles in it
#   cold       --no-pool: everything started for this run (what the very first run pays)
#   gcc cold   --no-pool --compiler gcc: the gcc + ld build (C++ submissions, tcc's refusals)
# each sandboxed; plus pooled and cold --no-sandbox. Prints medians, ratios, the time split of
# the last runs and peak memory.
#   bench/run/bench_run.sh [N=15] [BUILD=build]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
n=${1:-15}
build=${2:-$root/build}
glgrade=$build/glgrade
src=$root/reference_labs/lab02/patrat.c
script=$root/bench/run/patrat3.script.json
tmp=$(mktemp -d)
export GLGRADE_POOL_SOCKET=$tmp/sock/pool.sock
mkdir -m 700 "$tmp/sock"
trap '"$glgrade" pool stop >/dev/null 2>&1 || true; rm -rf "$tmp"' EXIT
mkdir -p "$tmp/inc/GL"
cp "$root/harness/include/glos.h" "$root/harness/include/windows.h" "$tmp/inc/"
cp "$root/harness/include/GL/glaux.h" "$tmp/inc/GL/"

# The daemon, started and waited for (it says "ready" once its first runners are warm).
exec 7< <("$glgrade" pool serve --isolation sandboxed --idle-seconds 600 --ready-fd 1)
read -r -u 7 ready
"$glgrade" run "$src" --script "$script" --out "$tmp/w" --no-sandbox >/dev/null 2>&1  # warms "none"

ms() { echo "($2 - $1) * 1000" | bc -l; }
declare -a gcc_t pooled_t cold_t gcccold_t pooled_ns_t cold_ns_t
for ((i = 0; i < n; i++)); do
  a=$EPOCHREALTIME; gcc -c -I "$tmp/inc" "$src" -o "$tmp/p.o" -w; b=$EPOCHREALTIME
  gcc_t+=("$(ms "$a" "$b")")
  a=$EPOCHREALTIME; "$glgrade" run "$src" --script "$script" --out "$tmp/pooled" 2>/dev/null
  b=$EPOCHREALTIME; pooled_t+=("$(ms "$a" "$b")")
  a=$EPOCHREALTIME; "$glgrade" run "$src" --script "$script" --out "$tmp/cold" --no-pool 2>/dev/null
  b=$EPOCHREALTIME; cold_t+=("$(ms "$a" "$b")")
  a=$EPOCHREALTIME
  "$glgrade" run "$src" --script "$script" --out "$tmp/gcccold" --no-pool --compiler gcc 2>/dev/null
  b=$EPOCHREALTIME; gcccold_t+=("$(ms "$a" "$b")")
  a=$EPOCHREALTIME
  "$glgrade" run "$src" --script "$script" --out "$tmp/pooled_ns" --no-sandbox 2>/dev/null
  b=$EPOCHREALTIME; pooled_ns_t+=("$(ms "$a" "$b")")
  a=$EPOCHREALTIME
  "$glgrade" run "$src" --script "$script" --out "$tmp/cold_ns" --no-sandbox --no-pool 2>/dev/null
  b=$EPOCHREALTIME; cold_ns_t+=("$(ms "$a" "$b")")
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
g=$(median "${gcc_t[@]}")
echo "runs: $n (interleaved)"
printf '%-42s median %6.1f ms\n' "gcc -c patrat.c (baseline)" "$g"
line() {
  local label=$1; shift
  local m; m=$(median "$@")
  printf '%-42s median %6.1f ms   ratio %.2f x gcc -c\n' "$label" "$m" "$(echo "$m / $g" | bc -l)"
}
line "glgrade run, pooled (sandboxed)" "${pooled_t[@]}"
line "glgrade run --no-pool (sandboxed, cold)" "${cold_t[@]}"
line "glgrade run --no-pool --compiler gcc" "${gcccold_t[@]}"
line "glgrade run --no-sandbox, pooled" "${pooled_ns_t[@]}"
line "glgrade run --no-sandbox --no-pool" "${cold_ns_t[@]}"
for mode in pooled cold gcccold; do
  python3 - "$tmp/$mode/run.json" "$mode" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
t = j["timing"]
r = {k: round(v, 1) for k, v in t.get("runner_ms", {}).items() if k != "waiting_for_program"}
mem = j["run"]["peak_memory_bytes"] / 2**20
print(f"{sys.argv[2]:8}: verdict {j['verdict']}, {j['compile']['compiler']}, runner {j.get('runner')}; "
      f"host: staging {t['staging_ms']:.1f}, compile {t['compile_ms']:.1f}, run {t['run_ms']:.1f}, "
      f"writing {t['writing_ms']:.1f}, total {t['total_ms']:.1f} ms; runner phases {r}; "
      f"run peak memory {mem:.1f} MiB ({j['run']['memory_accounting']})")
PY
done
/usr/bin/time -f 'whole glgrade run --no-sandbox --no-pool, max RSS of one process: %M KiB' \
  "$glgrade" run "$src" --script "$script" --out "$tmp/rss" --no-sandbox --no-pool 2>&1 >/dev/null | tail -1
