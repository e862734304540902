#!/usr/bin/env bash
# glgrade run of lab 2's patrat.c with three captures, against a plain `gcc -c` of the same file
# against the system GL headers (<GL/gl.h> with <GL/glext.h>, <GL/glu.h>; glgrade's small
# glos.h, windows.h and GL/glaux.h, which the file needs and the system lacks), measured
# interleaved in one run. Prints medians, the ratio, the time split and peak memory.
#   bench/run/bench_run.sh [N=15] [BUILD=build]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
n=${1:-15}
build=${2:-$root/build}
glgrade=$build/glgrade
src=$root/reference_labs/lab02/patrat.c
script=$root/bench/run/patrat3.script.json
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/inc/GL"
cp "$root/harness/include/glos.h" "$root/harness/include/windows.h" "$tmp/inc/"
cp "$root/harness/include/GL/glaux.h" "$tmp/inc/GL/"

now() { date +%s.%N; }
declare -a gcc_t plain_t boxed_t
for ((i = 0; i < n; i++)); do
  t0=$(now); gcc -c -I "$tmp/inc" "$src" -o "$tmp/p.o" -w; t1=$(now)
  gcc_t+=("$(echo "$t1 - $t0" | bc -l)")
  t0=$(now); "$glgrade" run "$src" --script "$script" --out "$tmp/plain" --no-sandbox 2>/dev/null
  t1=$(now); plain_t+=("$(echo "$t1 - $t0" | bc -l)")
  t0=$(now); "$glgrade" run "$src" --script "$script" --out "$tmp/boxed" 2>/dev/null; t1=$(now)
  boxed_t+=("$(echo "$t1 - $t0" | bc -l)")
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
g=$(median "${gcc_t[@]}"); p=$(median "${plain_t[@]}"); b=$(median "${boxed_t[@]}")
echo "runs: $n (interleaved)"
printf 'gcc -c patrat.c            median %.1f ms\n' "$(echo "$g * 1000" | bc -l)"
printf 'glgrade run --no-sandbox   median %.1f ms   ratio %.2f x gcc -c\n' \
  "$(echo "$p * 1000" | bc -l)" "$(echo "$p / $g" | bc -l)"
printf 'glgrade run (sandboxed)    median %.1f ms   ratio %.2f x gcc -c, %.2f x unsandboxed\n' \
  "$(echo "$b * 1000" | bc -l)" "$(echo "$b / $g" | bc -l)" "$(echo "$b / $p" | bc -l)"
for mode in plain boxed; do
  python3 - "$tmp/$mode/run.json" "$mode" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
t = j["timing"]
print(f"{sys.argv[2]:5}: verdict {j['verdict']}, captures {len(j['captures'])}; last run split: "
      f"compile {t['compile_ms']:.1f} ms (wall, overlapping the runner's start-up), "
      f"run {t['run_ms']:.1f} ms after the compile, total {t['total_ms']:.1f} ms; "
      f"peak memory: compile {j['compile']['step']['peak_memory_bytes']/2**20:.1f} MiB, "
      f"run {j['run']['peak_memory_bytes']/2**20:.1f} MiB ({j['run']['memory_accounting']})")
PY
done
/usr/bin/time -f 'whole glgrade run --no-sandbox, max RSS of one process: %M KiB' \
  "$glgrade" run "$src" --script "$script" --out "$tmp/rss" --no-sandbox 2>&1 >/dev/null | tail -1
