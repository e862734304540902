#!/usr/bin/env bash
# Smoke test of docker/compose.yaml with podman-compose (Debian's package): starts PostgreSQL,
# the API server and two workers from the image localhost/glgrade:latest, logs in, submits
# lab 2's reference solution, polls until it is graded, checks full marks and that the run was
# boxed with cgroup accounting, and tears everything down (volumes too), also on failure.
#   docker/smoke.sh              (build the image first: docker/README.md)
# Prints the seconds from `up` to an answering API and from submission to graded.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
export CONTAINERS_CONF=${CONTAINERS_CONF:-$here/podman-here.conf}
export GLGRADE_PORT=${GLGRADE_PORT:-18080}
export GLGRADE_DB_PASSWORD=${GLGRADE_DB_PASSWORD:-db-$(od -An -N8 -tx1 /dev/urandom | tr -d ' \n')}
export GLGRADE_ADMIN_PASSWORD=${GLGRADE_ADMIN_PASSWORD:-ad-$(od -An -N8 -tx1 /dev/urandom | tr -d ' \n')}
project=${GLGRADE_SMOKE_PROJECT:-glgrade-smoke}
B=http://127.0.0.1:$GLGRADE_PORT

compose() { podman-compose -p "$project" -f "$here/compose.yaml" "$@"; }
fail() {
  echo "smoke: FAILED: $*" >&2
  cat "$log" >&2
  for c in $(podman ps -a --filter "label=io.podman.compose.project=$project" --format '{{.Names}}'); do
    echo "--- logs of $c" >&2
    podman logs --tail 30 "$c" >&2 || true
  done
  exit 1
}
log=$(mktemp)
teardown() {
  compose down -v >/dev/null 2>&1 || true
  # podman-compose 1.0.3 leaves the project's network behind.
  podman network rm -f "${project}_default" >/dev/null 2>&1 || true
}
trap 'teardown; rm -f "$log"' EXIT
json() { python3 -c 'import json,sys; d=json.load(sys.stdin); print(eval(sys.argv[1], {}, {"d": d}))' "$1"; }
now() { date +%s.%N; }

teardown
t_up=$(now)
compose up -d >"$log" 2>&1 || fail "podman-compose up"
for _ in $(seq 240); do
  curl -sf "$B/healthz" >/dev/null 2>&1 && break
  sleep 0.5
done
curl -sf "$B/healthz" >/dev/null || fail "the API did not answer on $B/healthz within 120 s"
t_ready=$(now)

T=$(curl -sf "$B/api/v1/login" -d "{\"username\":\"admin\",\"password\":\"$GLGRADE_ADMIN_PASSWORD\"}" |
  json 'd["token"]') || fail "log-in refused"
auth=(-H "Authorization: Bearer $T")
t_sub=$(now)
id=$(curl -sf "$B/api/v1/submissions" "${auth[@]}" -F assignment=lab02/app1 \
  -F "files=@$root/reference_labs/lab02/app1_patrat.c" | json 'd["id"]') || fail "submission refused"
status=queued
for _ in $(seq 600); do
  s=$(curl -sf "$B/api/v1/submissions/$id" "${auth[@]}") || fail "status of $id"
  status=$(json 'd["status"]' <<<"$s")
  [ "$status" = graded ] || [ "$status" = failed ] && break
  sleep 0.5
done
t_graded=$(now)
[ "$status" = graded ] || fail "submission $id ended as '$status': $(json 'd.get("error")' <<<"$s")"
score=$(json '(d["score"], d["max_score"], d["verdict"])' <<<"$s")
[ "$(json 'd["score"] == d["max_score"] and d["verdict"] == "ok"' <<<"$s")" = True ] ||
  fail "expected full marks with verdict ok, got (score, max, verdict) = $score"

grade=$(curl -sf "$B/api/v1/submissions/$id/grade" "${auth[@]}") || fail "grade of $id"
run_url=$(json 'd["runs"][0]["url"]' <<<"$grade")
run=$(curl -sf "$B$run_url" "${auth[@]}") || fail "run.json at $run_url"
boxed=$(json '(d["run"]["isolation"], d["run"]["memory_accounting"])' <<<"$run")
case "$boxed" in
  *UNSAFE*|*rlimit*) fail "the run was not boxed with cgroups: (isolation, accounting) = $boxed" ;;
esac
curl -sf "$B/api/v1/submissions/$id/feedback?lang=en" "${auth[@]}" | grep -q . || fail "no feedback"
runner=$(json 'd.get("runner")' <<<"$run")
# Work folders closed by ACL entries and the shader database writable by its writer alone need
# the container's /tmp and the data volume to keep ACLs; the workers say so when they do not.
said=$(for svc in worker-1 worker-2; do podman logs "${project}_${svc}_1" 2>&1; done |
       grep -E 'keeps no ACLs|no shader cache' || true)
[ -z "$said" ] || fail "a worker runs with open work folders or without its shader cache: $said"

# The service runs as the user glgrade with CAP_SETUID, CAP_SETGID and CAP_KILL only (0xe0).
for svc in api worker-1; do
  st=$(podman exec "${project}_${svc}_1" cat /proc/1/status) || fail "cannot look into $svc"
  uid=$(awk '/^Uid:/ {print $2}' <<<"$st")
  capeff=$(awk '/^CapEff:/ {print $2}' <<<"$st")
  capbnd=$(awk '/^CapBnd:/ {print $2}' <<<"$st")
  [ "$uid" != 0 ] && [ "$capeff" = 00000000000000e0 ] && [ "$capbnd" = 00000000000000e0 ] ||
    fail "$svc runs as uid $uid with CapEff $capeff, CapBnd $capbnd (expected non-root, e0, e0)"
done

printf 'smoke: OK  submission %s: (score, max, verdict) = %s; run (isolation, accounting) = %s, runner %s\n' \
  "$id" "$score" "$boxed" "$runner"
printf 'smoke: api and worker-1 run as uid %s with CapEff=CapBnd=%s (SETUID, SETGID, KILL)\n' "$uid" "$capeff"
printf 'smoke: up -> API answering %.1f s; submitted -> graded %.1f s\n' \
  "$(awk "BEGIN{print $t_ready - $t_up}")" "$(awk "BEGIN{print $t_graded - $t_sub}")"
