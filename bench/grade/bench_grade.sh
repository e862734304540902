#!/usr/bin/env bash
# `glgrade grade` of a submission with its reference renders cached, against `glgrade run` of
# the same submission and scenario, interleaved in one run, both through a warm pool daemon
# (the default after the first run), sandboxed. Also `glgrade check` over every rubric, timed
# once. Wall time from bash's EPOCHREALTIME. Prints medians, the ratio, and the grade's own time
# split (grade.json timing) of the last run.
#   bench/grade/bench_grade.sh [N=15] [ASSIGNMENT=lab02/app1] [FILE] [BUILD=build]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
n=${1:-15}
id=${2:-lab02/app1}
file=${3:-$root/reference_labs/lab02/variants/app1/bug_up_down_swapped.c}
build=${4:-$root/build}
glgrade=$build/glgrade
tmp=$(mktemp -d)
export GLGRADE_POOL_SOCKET=$tmp/sock/pool.sock GLGRADE_CACHE=$tmp/cache
mkdir -m 700 "$tmp/sock"
trap '"$glgrade" pool stop >/dev/null 2>&1 || true; rm -rf "$tmp"' EXIT

# The scenario of the rubric as a script file for `glgrade run` (its first scenario).
python3 - "$root/rubrics/$id.json" "$tmp/script.json" <<'PY'
import json, re, sys, os
text = open(sys.argv[1]).read()
text = re.sub(r'^\s*//.*$', '', text, flags=re.M)
r = json.loads(text)
s = r["scenarios"][0]
if "script" in s:
    script = s["script"]
else:
    script = json.load(open(os.path.join(os.path.dirname(sys.argv[1]), s["script_file"])))
json.dump(script, open(sys.argv[2], "w"))
PY
exec 7< <("$glgrade" pool serve --isolation sandboxed --idle-seconds 600 --ready-fd 1)
read -r -u 7 ready
# Fill the reference cache and warm everything once.
"$glgrade" grade -a "$id" "$file" --out "$tmp/g" >/dev/null 2>&1
"$glgrade" run "$file" --script "$tmp/script.json" --out "$tmp/r" >/dev/null 2>&1

ms() { echo "($2 - $1) * 1000" | bc -l; }
declare -a run_t grade_t
for ((i = 0; i < n; i++)); do
  a=$EPOCHREALTIME; "$glgrade" run "$file" --script "$tmp/script.json" --out "$tmp/r" 2>/dev/null
  b=$EPOCHREALTIME; run_t+=("$(ms "$a" "$b")")
  a=$EPOCHREALTIME; "$glgrade" grade -a "$id" "$file" --out "$tmp/g" 2>/dev/null
  b=$EPOCHREALTIME; grade_t+=("$(ms "$a" "$b")")
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
r=$(median "${run_t[@]}")
g=$(median "${grade_t[@]}")
echo "runs: $n (interleaved), $id, $(basename "$file")"
printf '%-44s median %6.1f ms\n' "glgrade run (baseline)" "$r"
printf '%-44s median %6.1f ms   ratio %.2f x glgrade run\n' "glgrade grade (references cached)" "$g" \
  "$(echo "$g / $r" | bc -l)"
python3 - "$tmp/g/timing.json" <<'PY' || true
import json, sys
t = json.load(open(sys.argv[1]))
print("grade split (ms): " + ", ".join(f"{k} {v:.1f}" for k, v in t.items()))
PY
if [ "${BENCH_CHECK:-1}" = 1 ]; then
  a=$EPOCHREALTIME
  "$glgrade" check --jobs 2 >"$tmp/check.txt" 2>&1 || true
  b=$EPOCHREALTIME
  tail -1 "$tmp/check.txt"
  printf 'glgrade check over every rubric, -j2: %.1f s wall\n' "$(echo "$b - $a" | bc -l)"
fi
