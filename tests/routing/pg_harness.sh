#!/usr/bin/env bash
# A throw-away PostgreSQL + PostGIS + pgRouting server for the tests and the routing
# benchmark: its own data directory, a Unix socket in it, TCP on 127.0.0.1 only.
#   pg_harness.sh start DIR PORT   -> initdb + start; prints nothing on success
#   pg_harness.sh psql DIR PORT [psql args...]
#   pg_harness.sh stop DIR PORT
# As root it runs the server as the `postgres` user (initdb refuses root). Exit 77 when
# PostgreSQL 15 is not installed (ctest: skipped).
set -euo pipefail
cmd=$1 dir=$2 port=$3
shift 3
bin=/usr/lib/postgresql/15/bin
[ -x "$bin/initdb" ] || { echo "pg_harness: PostgreSQL 15 not installed (scripts/setup-deps.sh installs it)" >&2; exit 77; }
as_pg() {
  if [ "$(id -u)" -eq 0 ]; then runuser -u postgres -- "$@"; else "$@"; fi
}
case "$cmd" in
  start)
    mkdir -p "$dir"
    [ "$(id -u)" -eq 0 ] && chown postgres "$dir"
    as_pg "$bin/initdb" -D "$dir/data" -A trust -U indoorkit -E UTF8 --locale=C >"$dir/initdb.log" 2>&1 ||
      { cat "$dir/initdb.log" >&2; exit 1; }
    as_pg "$bin/pg_ctl" -D "$dir/data" -l "$dir/server.log" -w -t 60 \
      -o "-p $port -k $dir -c listen_addresses=127.0.0.1 -c fsync=off -c synchronous_commit=off -c full_page_writes=off" start >/dev/null ||
      { cat "$dir/server.log" >&2; exit 1; }
    as_pg "$bin/createdb" -h "$dir" -p "$port" -U indoorkit indoorkit
    ;;
  psql)
    as_pg "$bin/psql" -X -q -v ON_ERROR_STOP=1 -h "$dir" -p "$port" -U indoorkit -d indoorkit "$@"
    ;;
  stop)
    as_pg "$bin/pg_ctl" -D "$dir/data" -m immediate -w stop >/dev/null 2>&1 || true
    rm -rf "$dir"
    ;;
  *) echo "usage: pg_harness.sh start|psql|stop DIR PORT" >&2; exit 2 ;;
esac
