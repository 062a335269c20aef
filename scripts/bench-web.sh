#!/usr/bin/env bash
# Load figures for BENCHMARKS.md: the plan page and the team-leader page under 100 concurrent
# connections (wrk, loopback) on a generated 600-worker season, while nightly imports of one
# day's check-ins are pushed to POST /api/v1/imports alongside. Not a test: run it by hand.
#   scripts/bench-web.sh [DATABASE_URL]      (default: a fresh SQLite file)
# Needs wrk (Debian package `wrk`) and curl.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
harvest="$PWD/target/release/harvest"
work="$(mktemp -d)"
server_pid=""
trap '[ -n "$server_pid" ] && kill "$server_pid" 2>/dev/null; rm -rf "$work"' EXIT
db="${1:-sqlite://$work/bench.db}"
port=3917
base="http://127.0.0.1:$port"
seconds="${BENCH_SECONDS:-30}"

echo "Generating 600 workers x 40 fields x 60 days (seed 1)"
"$harvest" sample-data --out "$work/season" --seed 1 --workers 600 --fields 40 --days 60 > /dev/null
# The season's last 12 days of check-ins are left out of the first import: they are the
# "nightly" files pushed one after another while the pages are under load.
mkdir "$work/nightly"
ls "$work"/season/checkins_*.csv | tail -n 12 | xargs -I{} mv {} "$work/nightly/"
plan_date="$(ls "$work"/season/yields_*.csv | tail -n 1 | sed 's/.*yields_\(.*\)\.csv/\1/')"
echo "Importing the season into $db"
"$harvest" --database-url "$db" import "$work/season" > /dev/null
"$harvest" --database-url "$db" plan --date "$plan_date" > /dev/null
"$harvest" --database-url "$db" plan --date "$plan_date" --publish > /dev/null
leader="$(head -n 2 "$work/season/yields_$plan_date.csv" | tail -n 1 | cut -d, -f4)"
echo "bench-manager-password" | "$harvest" --database-url "$db" user add --login bench-manager --role manager --password-stdin > /dev/null
echo "bench-leader-password" | "$harvest" --database-url "$db" user add --login bench-leader --role team_leader --team-leader "$leader" --password-stdin > /dev/null
token="$("$harvest" --database-url "$db" user token --login bench-manager --name nightly | tail -n 1 | awk '{print $NF}')"
plan_id="$("$harvest" --database-url "$db" plan --date "$plan_date" --show --json | grep -o '"plan_id":[0-9]*' | head -n 1 | cut -d: -f2)"

"$harvest" --database-url "$db" serve --bind "127.0.0.1:$port" > "$work/serve.log" 2>&1 &
server_pid=$!
for _ in $(seq 1 50); do curl -fs "$base/healthz" > /dev/null && break; sleep 0.2; done

session() { # login password -> the session cookie
    curl -fs -o /dev/null -c - -H "Origin: $base" --data-urlencode "login=$1" \
        --data-urlencode "password=$2" --data "next=" "$base/login" | awk '$6 == "harvest_session" {print $6 "=" $7}'
}
manager_cookie="$(session bench-manager bench-manager-password)"
leader_cookie="$(session bench-leader bench-leader-password)"

push() { # pushes one day's file; prints its wall time in seconds
    local start end
    start=$(date +%s.%N)
    curl -fs -o "$work/push.json" -H "Authorization: Bearer $token" \
        --data-binary "@$1" "$base/api/v1/imports?name=$(basename "$1")"
    grep -q '"already_imported":false' "$work/push.json" || { echo "FAIL: push of $1: $(cat "$work/push.json")" >&2; exit 1; }
    end=$(date +%s.%N)
    echo "$end - $start" | bc
}
nightly=("$work"/nightly/checkins_*.csv)

echo "One nightly file alone: $(($(wc -l < "${nightly[0]}") - 1)) rows, imported in $(push "${nightly[0]}") s"
next=1
for page in "/plans/$plan_id|$manager_cookie|plan page" "/team/$plan_date|$leader_cookie|team-leader page"; do
    IFS='|' read -r path cookie label <<< "$page"
    status="$(curl -s -o /dev/null -w '%{http_code}' -H "Cookie: $cookie" "$base$path")"
    [ "$status" = 200 ] || { echo "FAIL: $label $path answered $status" >&2; exit 1; }
    echo "wrk: $label $path, 100 connections, ${seconds} s, nightly files pushed alongside"
    ( for file in "${nightly[@]:$next:5}"; do sleep 2; push "$file"; done > "$work/pushes.txt" ) &
    pusher=$!
    wrk -t2 -c100 -d"${seconds}s" --latency -H "Cookie: $cookie" "$base$path" \
        | grep -E "Latency|50%|90%|99%|Requests/sec|requests in|Non-2xx|Socket errors"
    wait "$pusher"
    echo "  nightly files imported during the run: $(wc -l < "$work/pushes.txt"), seconds each: $(tr '\n' ' ' < "$work/pushes.txt")"
    next=$((next + 5))
done
