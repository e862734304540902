#!/usr/bin/env bash
# The service under a deadline burst (issue 12, "Speed and load"), in one run:
#   1. each assignment's reference once, cold: fills the reference cache the later runs share
#      (a server that has been up has it; the first grade of an assignment renders it);
#   2. the burst of N distinct submissions, default configuration (SQLite, 2 workers in serve);
#   3. SMALL identical submissions (grade reuse);
#   4. SMALL distinct submissions with 1, 2 and 4 workers (throughput; 1 worker is the baseline);
#   5. SMALL with PostgreSQL: serve's 2 workers, then 2 `glgrade worker` processes of 1 worker.
# Each run prints the load average before and after it: the machine is shared.
#   bench/server/bench_server.sh [N=1000] [SMALL=200] [BUILD=build]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
n=${1:-1000}
small=${2:-200}
build=${3:-$root/build}
bench=$build/bench/server/bench_server
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# mktemp's 0700 would keep the slots' UIDs out of the cache folder below it, and serve would then
# run without the shader database ("no shader cache": every run compiles its shaders), which is
# not the default configuration this measures.
chmod 0755 "$tmp"
export GLGRADE_POOL_SOCKET=${GLGRADE_POOL_SOCKET:-$tmp/pool.sock}
cache=$tmp/cache
status=0
run() { "$bench" --cache "$cache" "$@" || status=1; echo; }

run --references --label "cold cache"
run -n "$n" --label "deadline burst"
run -n "$small" --identical --label "identical"
declare -A rate
for w in 1 2 4; do
  out=$("$bench" --cache "$cache" -n "$small" --workers "$w" --label "workers $w") || status=1
  echo "$out"; echo
  rate[$w]=$(sed -n 's/.*; \([0-9.]*\) submissions\/s$/\1/p' <<<"$out")
done
run -n "$small" --db postgresql --workers 2 --label "postgresql, serve's workers"
run -n "$small" --db postgresql --worker-procs 2 --workers 1 --label "postgresql, 2 worker processes"
echo "throughput ratio against 1 worker: 2 workers $(bc -l <<<"${rate[2]} / ${rate[1]}" | cut -c1-4)," \
  "4 workers $(bc -l <<<"${rate[4]} / ${rate[1]}" | cut -c1-4)"
exit $status
