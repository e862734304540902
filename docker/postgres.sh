#!/bin/sh
# The `db` service of docker/compose.yaml: Debian's PostgreSQL 15 from the same image (no other
# image is needed, and none can be pulled here), run as `postgres`. On first start it makes the
# cluster, the role `glgrade` with GLGRADE_DB_PASSWORD and its database `glgrade`.
set -eu
bin=/usr/lib/postgresql/15/bin
data=${PGDATA:-/var/lib/postgresql/data}
port=${PGPORT:-5432}
: "${GLGRADE_DB_PASSWORD:?glgrade-postgres: set GLGRADE_DB_PASSWORD}"
as_pg() { setpriv --reuid=postgres --regid=postgres --init-groups --inh-caps=-all --no-new-privs -- "$@"; }

mkdir -p "$data" && chmod 700 "$data" && chown postgres:postgres "$data"
if [ ! -s "$data/PG_VERSION" ]; then
  as_pg "$bin/initdb" -D "$data" -U postgres -E UTF8 --auth-local=peer --auth-host=scram-sha-256
  echo "host all all all scram-sha-256" >>"$data/pg_hba.conf"
  as_pg "$bin/pg_ctl" -D "$data" -w -o "-c listen_addresses='' -c unix_socket_directories=/tmp" start
  printf "CREATE ROLE glgrade LOGIN PASSWORD '%s';\nCREATE DATABASE glgrade OWNER glgrade;\n" \
    "$(printf %s "$GLGRADE_DB_PASSWORD" | sed "s/'/''/g")" |
    as_pg psql -v ON_ERROR_STOP=1 -q -h /tmp -U postgres -d postgres
  as_pg "$bin/pg_ctl" -D "$data" -w stop
fi
exec setpriv --reuid=postgres --regid=postgres --init-groups --inh-caps=-all --no-new-privs \
  -- "$bin/postgres" -D "$data" -c listen_addresses="${PG_LISTEN:-*}" -c port="$port" \
  -c unix_socket_directories=/tmp
