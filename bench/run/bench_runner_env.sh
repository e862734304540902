#!/usr/bin/env bash
# The CPU and page faults of one glgrade-runner run (lab 9's app3_material.c: tcc compile, five
# captures at 600x450, no shader cache) and of one glgrade-vrml render (lab 1's inverted cube),
# unsandboxed, with the box's environment (harness/run/steps.cpp) as it was before
# GLIBC_TUNABLES=glibc.malloc.hugetlb=1 and with it, interleaved. The baseline is the first.
# Needs GNU time (/usr/bin/time, Debian package `time`).
#   bench/run/bench_runner_env.sh [N=21] [BUILD=build]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
n=${1:-21}
build=${2:-$root/build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/src" "$tmp/home"
cp "$root/reference_labs/lab09/app3_material.c" "$tmp/src/"
cp "$root/reference_labs/lab09/app3_material.script.json" "$tmp/script.json"
printf 'program {"tcc":true,"sources":["app3_material.c"],"include":["%s"],"wrap_list":"%s","script":"%s","program":"app3_material","renames":[],"so":""}\n' \
  "$root/harness/include" "$build/runtime/wrap.rsp" "$tmp/script.json" >"$tmp/program.txt"
wrl=$root/reference_labs/lab01/app1_cub_inversat.wrl

base=(PATH=/usr/bin:/bin LANG=C.UTF-8 LP_NUM_THREADS=0 MESA_SHADER_CACHE_DISABLE=true
      GALLIUM_DRIVER=llvmpipe GALLIVM_PERF=nopt MALLOC_ARENA_MAX=2 HOME="$tmp/home" TMPDIR="$tmp")
huge=GLIBC_TUNABLES=glibc.malloc.hugetlb=1

# One run: prints "cpu_ms minor_faults"; fails when the program did not end its run.
runner() {
  (cd "$tmp/src" && env -i "${base[@]}" "$@" /usr/bin/time -f '%U %S %R' -o "$tmp/t" \
      "$build/runtime/glgrade-runner" <"$tmp/program.txt" 3>"$tmp/results" >/dev/null 2>&1)
  grep -q '"type":"end"' "$tmp/results"
  awk '{printf "%.0f %d\n", ($1 + $2) * 1000, $3}' "$tmp/t"
}
vrml() {
  env -i "${base[@]}" "$@" /usr/bin/time -f '%U %S %R' -o "$tmp/t" \
      "$build/harness/vrml/glgrade-vrml" "$wrl" 3>"$tmp/results" >/dev/null 2>&1
  grep -q '"type":"end"' "$tmp/results"
  awk '{printf "%.0f %d\n", ($1 + $2) * 1000, $3}' "$tmp/t"
}

declare -a r0c r0f r1c r1f v0c v0f v1c v1f
for ((i = 0; i < n; i++)); do
  read -r c f < <(runner); r0c+=("$c"); r0f+=("$f")
  read -r c f < <(runner "$huge"); r1c+=("$c"); r1f+=("$f")
  read -r c f < <(vrml); v0c+=("$c"); v0f+=("$f")
  read -r c f < <(vrml "$huge"); v1c+=("$c"); v1f+=("$f")
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
echo "runs: $n each (interleaved); CPU = user + system (GNU time, 10 ms resolution)"
row() {
  printf '%-34s CPU median %5s ms   minor faults median %6s   CPU ratio %.2f x baseline\n' \
    "$1" "$(median "${@:4}")" "$3" "$(echo "$(median "${@:4}") / $2" | bc -l)"
}
b=$(median "${r0c[@]}"); row "runner, before (baseline)" "$b" "$(median "${r0f[@]}")" "${r0c[@]}"
row "runner, malloc in huge pages" "$b" "$(median "${r1f[@]}")" "${r1c[@]}"
b=$(median "${v0c[@]}"); row "glgrade-vrml, before (baseline)" "$b" "$(median "${v0f[@]}")" "${v0c[@]}"
row "glgrade-vrml, malloc in huge pages" "$b" "$(median "${v1f[@]}")" "${v1c[@]}"
