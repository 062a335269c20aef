#!/usr/bin/env bash
# Figures for BENCHMARKS.md ("The day as it goes (issue 31)"): `harvest today` and its re-plan
# end to end on the 600-worker bench season (sample-data --workers 600 --fields 40
# --team-leaders 20 --days 60), its last day planned and published and its morning push
# (the trays scanned by 10:00) imported, as the demo's day is. Not a test: run it by hand.
#
#   scripts/bench-today.sh [RUNS]     RUNS timed runs of each command (default 5)
#
# HARVEST=PATH measures that binary instead of building this checkout's release build.
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-5}"
if [ -n "${HARVEST:-}" ]; then
    harvest="$(realpath "$HARVEST")"
else
    cargo build --release --quiet
    harvest="$PWD/target/release/harvest"
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
h() { "$harvest" --database-url "sqlite://$work/bench.db" "$@"; }

echo "== machine: $(nproc) CPUs, $(uname -sr); $(uptime)"
"$harvest" sample-data --out "$work/season" --seed 1 --workers 600 --fields 40 \
    --team-leaders 20 --days 60 --xlsx-weeks 0 > /dev/null
day="$(find "$work/season" -maxdepth 1 -name 'yields_*.csv' | sort | tail -n 1 \
    | sed 's/.*yields_\(.*\)\.csv/\1/')"
mkdir "$work/held"
mv "$work/season/checkins_${day}.csv" "$work/season/checkins_${day}_morning.csv" \
    "$work/season/timesheet_${day}.csv" "$work/held/"
h import "$work/season" > /dev/null
h plan --date "$day" > /dev/null
h plan --date "$day" --publish > /dev/null
h import "$work/held/checkins_${day}_morning.csv" > /dev/null
echo "== $day: $(h today --date "$day" --json | jq -r '"\(.teams | length) teams, \([.teams[].present | length] | add) workers scanning, at \(.at)"')"

time_runs() { # LABEL ARGS... -> the fastest and the median of $runs runs, in seconds
    local label="$1" times=()
    shift
    for _ in $(seq 1 "$runs"); do
        local start end
        start="$(date +%s.%N)"
        h "$@" > "$work/out.json"
        end="$(date +%s.%N)"
        times+=("$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')")
    done
    local sorted
    sorted="$(printf '%s\n' "${times[@]}" | sort -n)"
    printf '%-44s fastest %6.3f s  median %6.3f s  (%s runs)\n' "$label" \
        "$(echo "$sorted" | head -n 1)" "$(echo "$sorted" | sed -n "$(( (runs + 1) / 2 ))p")" "$runs"
}
time_runs "harvest today --json" today --date "$day" --json
time_runs "harvest today --replan --json (20 moves)" today --date "$day" --replan --max-moves 20 --json
echo "   re-plan: $(jq -r '"\(.moves | length) moves, the day ends \(.projected_end_after) instead of \(.projected_end_before)"' "$work/out.json")"
time_runs "harvest today --replan --max-moves 5 --json" today --date "$day" --replan --max-moves 5 --json
echo "   re-plan: $(jq -r '"\(.moves | length) moves, the day ends \(.projected_end_after) instead of \(.projected_end_before)"' "$work/out.json")"
echo "== $(uptime)"
