#!/usr/bin/env bash
# Load figures for BENCHMARKS.md ("Web under load"): the plan page, the team-leader page,
# the Today page and the others under 100 concurrent connections (wrk, loopback) on a generated 600-worker season, while
# nightly imports of one day's check-ins are pushed to POST /api/v1/imports alongside.
# Not a test (nothing here can fail a build): run it by hand.
#
#   scripts/bench-web.sh                      a fresh SQLite file in a temporary folder
#   scripts/bench-web.sh postgres://…/DBNAME  an EMPTY PostgreSQL database (createdb DBNAME)
#
# BENCH_SECONDS (default 30) sets each wrk run's length; HARVEST=PATH measures that binary
# (another commit's release build, for a before/after pair) instead of building this checkout's.
# Needs wrk, curl and jq.
set -euo pipefail
cd "$(dirname "$0")/.."
for tool in wrk curl jq; do
    command -v "$tool" > /dev/null || { echo "bench-web: needs $tool (apt-get install $tool)" >&2; exit 2; }
done
seconds="${BENCH_SECONDS:-30}"
if [ -n "${HARVEST:-}" ]; then
    harvest="$(realpath "$HARVEST")"
else
    cargo build --release --quiet
    harvest="$PWD/target/release/harvest"
fi
work="$(mktemp -d)"
server_pid=""
cleanup() {
    if [ -n "$server_pid" ]; then kill "$server_pid" 2> /dev/null || true; wait "$server_pid" 2> /dev/null || true; fi
    rm -rf "$work"
}
trap cleanup EXIT
db="${1:-sqlite://$work/bench.db}"
h() { "$harvest" --database-url "$db" "$@"; }

echo "== machine: $(nproc) CPUs, $(uname -sr); $(uptime)"
echo "== database: ${db%%\?*}"

# 600 workers on 40 fields in 20 teams over 60 picking days; no whole-season workbook, so
# that the check-ins held back below really are missing until they are pushed.
"$harvest" sample-data --out "$work/season" --seed 1 --workers 600 --fields 40 \
    --team-leaders 20 --days 60 --xlsx-weeks 0 > /dev/null
# The last day's morning push is the Today page's (scripts/bench-today.sh), not a nightly file.
rm -f "$work/season"/checkins_*_morning.csv
# The last 12 days' check-ins are held back: they are the nightly files pushed while the
# pages are under load (and one on an idle server, for comparison).
mkdir "$work/nightly"
find "$work/season" -maxdepth 1 -name 'checkins_*.csv' | sort | tail -n 12 \
    | xargs -I{} mv {} "$work/nightly/"
mapfile -t nightly < <(find "$work/nightly" -name 'checkins_*.csv' | sort)
plan_date="$(find "$work/season" -maxdepth 1 -name 'yields_*.csv' | sort | tail -n 1 \
    | sed 's/.*yields_\(.*\)\.csv/\1/')"

echo "== importing the season but its last 12 days' check-ins; planning $plan_date"
h import "$work/season" > /dev/null
plan_id="$(h plan --date "$plan_date" --json | jq -r '.plan_id')"
h plan --date "$plan_date" --publish > /dev/null
leader="$(h plan --show "$plan_id" --json | jq -r '.teams[0].team_leader')"
team_size="$(h plan --show "$plan_id" --json | jq -r '.teams[0].workers | length')"
# The leader's page shows the team's field plan: simulate the split once and store it, as
# the web's "Simulate runner split" does (a few seeds: the page, not the sweep, is measured).
h simulate --plan-date "$plan_date" --team "$leader" --seeds 4 --store > /dev/null
echo "   plan #$plan_id published; team leader '$leader' ($team_size workers) has a stored field plan"

echo "bench-manager-password" | h user add --login bench-manager --role manager --password-stdin > /dev/null
echo "bench-leader-password" | h user add --login bench-leader --role team_leader \
    --team-leader "$leader" --password-stdin > /dev/null
token="$(h user token --login bench-manager --name nightly 2> /dev/null)"

start_server() { # SERVE-OPTIONS... -> sets server_pid and base
    # Port 0: the server says where it listens on its first line. Started without the `h`
    # function, so that $! is the server itself (a subshell's pid would leave it running).
    "$harvest" --database-url "$db" serve --bind 127.0.0.1:0 "$@" > "$work/serve.log" 2>> "$work/serve.err" &
    server_pid=$!
    base=""
    for _ in $(seq 1 100); do
        base="$(grep -o 'http://127\.0\.0\.1:[0-9]*' "$work/serve.log" || true)"
        [ -n "$base" ] && curl -fs "$base/healthz" > /dev/null && break
        kill -0 "$server_pid" 2> /dev/null || { echo "FAIL: the server stopped: $(cat "$work/serve.err")" >&2; exit 1; }
        sleep 0.1
    done
    [ -n "$base" ] || { echo "FAIL: the server did not start" >&2; exit 1; }
}
start_server

session() { # LOGIN PASSWORD -> "harvest_session=TOKEN"
    curl -fs -o /dev/null -c - -H "Origin: $base" --data-urlencode "login=$1" \
        --data-urlencode "password=$2" --data "next=" "$base/login" \
        | awk '$6 == "harvest_session" { print $6 "=" $7 }'
}
manager_cookie="$(session bench-manager bench-manager-password)"
leader_cookie="$(session bench-leader bench-leader-password)"
[ -n "$manager_cookie" ] && [ -n "$leader_cookie" ] || { echo "FAIL: log-in gave no session cookie" >&2; exit 1; }

push() { # FILE -> "ROWS SECONDS" of one nightly import over the API, or exit 1
    local out="$work/push.json" seconds
    seconds="$(curl -s -o "$out" -w '%{time_total}' -H "Authorization: Bearer $token" \
        --data-binary "@$1" "$base/api/v1/imports?name=$(basename "$1")")"
    jq -e '.files[0].already_imported == false and .files[0].accepted > 0' "$out" > /dev/null \
        || { echo "FAIL: push of $(basename "$1"): $(head -c 300 "$out")" >&2; exit 1; }
    echo "$(jq -r '.files[0].rows_read' "$out") $seconds"
}

load() { # LABEL PATH COOKIE FILES... -> one summary line; pushes the FILES during the run
    local label="$1" path="$2" cookie="$3" status out="$work/wrk.txt" pusher=""
    shift 3
    status="$(curl -s -o "$work/page.html" -w '%{http_code}' -H "Cookie: $cookie" "$base$path")"
    [ "$status" = 200 ] || { echo "FAIL: $label $path answered $status" >&2; exit 1; }
    : > "$work/pushes.txt"
    if [ "$#" -gt 0 ]; then
        # Spread the pushes over the run: one every (seconds / (files + 1)) s.
        local gap=$((seconds / ($# + 1)))
        ( for file in "$@"; do sleep "$gap"; push "$file" >> "$work/pushes.txt"; done ) &
        pusher=$!
    fi
    wrk -t2 -c100 -d"${seconds}s" --latency -H "Cookie: $cookie" "$base$path" > "$out"
    [ -z "$pusher" ] || wait "$pusher"
    local p50 p99 rps total non2xx socket
    p50="$(awk '$1 == "50%" { print $2 }' "$out")"
    p99="$(awk '$1 == "99%" { print $2 }' "$out")"
    rps="$(awk '$1 == "Requests/sec:" { print $2 }' "$out")"
    total="$(awk '/requests in/ { print $1 }' "$out")"
    non2xx="$(awk -F': *' '/Non-2xx/ { print $2 }' "$out")"
    socket="$(grep -o 'Socket errors:.*' "$out" || true)"
    printf '%-34s %7s KB  p50 %8s  p99 %8s  %9s req/s  %8s requests  non-2xx %s  %s\n' \
        "$label" "$(($(wc -c < "$work/page.html") / 1024))" "$p50" "$p99" "$rps" "$total" \
        "${non2xx:-0}" "${socket:-socket errors: none}"
    if [ -s "$work/pushes.txt" ]; then
        echo "   imports alongside (rows s): $(paste -sd ',' "$work/pushes.txt" | sed 's/,/, /g')"
    fi
}

echo "== one nightly file at a time on the idle server (rows s): $(push "${nightly[0]}"), $(push "${nightly[1]}")"
echo "== wrk -t2 -c100 -d${seconds}s --latency, loopback"
load "/healthz (trivial page)" /healthz "$manager_cookie"
load "plan page /plans/$plan_id" "/plans/$plan_id" "$manager_cookie"
load "plan page + imports" "/plans/$plan_id" "$manager_cookie" "${nightly[@]:2:4}"
load "team-leader page /team/$plan_date" "/team/$plan_date" "$leader_cookie"
load "team-leader page + imports" "/team/$plan_date" "$leader_cookie" "${nightly[@]:6:4}"
# The day after and a week's pay: the latest day with scans (the pushes above moved it).
day="$(basename "${nightly[9]}" .csv)"; day="${day#checkins_}"
load "Pay page, the week to $day" "/pay?from=$(date -d "$day -6 days" +%F)&to=$day" "$manager_cookie"
load "day-after page /day/$day" "/day/$day" "$manager_cookie"
# What a page following a job asks once a second: the leader's own team's split (teams[0],
# position 0), so that the team is read for the leader's authorisation too.
load "job state /api/v1/jobs (leader)" "/api/v1/jobs?key=runners/$plan_id/0" "$leader_cookie"
echo "== one nightly file at a time on the idle server again (rows s): $(push "${nightly[10]}"), $(push "${nightly[11]}")"
# The Today page of the planned day, now that its scans are in, read at mid-morning.
load "Today page /today/$plan_date" "/today/$plan_date?at=10:00" "$manager_cookie"
# The price of asking the database for the session on every request (what two servers on one
# database would need for a logout to be seen at once): the same server, same sessions,
# with --session-cache-s 0 instead of the default 5 s.
kill "$server_pid"; wait "$server_pid" 2> /dev/null || true
start_server --session-cache-s 0
echo "== the same pages, the session asked of the database on every request (--session-cache-s 0)"
load "plan page, no session cache" "/plans/$plan_id" "$manager_cookie"
load "team-leader page, no session cache" "/team/$plan_date" "$leader_cookie"
errors="$(grep -c -i 'error\|panic' "$work/serve.err" || true)"
echo "== server log: $errors error lines; $(uptime)"
