#!/usr/bin/env bash
# Issue 14's import, nightly and model rows of BENCHMARKS.md: the databases' own bulk loaders
# (the floors) and two harvest binaries (before and after) on the same files, in one run.
# Not a test: run it by hand, and note `uptime` (printed) next to the figures.
#
#   bench/issue-14-imports.sh BEFORE_BIN AFTER_BIN [PG_URL] [RUNS]
#
# BEFORE_BIN/AFTER_BIN: release builds of `harvest` (e.g. main's and this branch's).
# PG_URL: a PostgreSQL server (default postgres://postgres@127.0.0.1:5432); the script makes
# and drops the databases harvest_i14_*. RUNS: how many times each timing is taken (default 3;
# every run is printed, BENCHMARKS.md quotes the range). SKIP_1M=1 leaves out the 1 M-row
# imports (the floors with them) and times only the season, the nightly file and the model.
set -euo pipefail
before="$(realpath "${1:?before binary}")"
after="$(realpath "${2:?after binary}")"
pg="${3:-postgres://postgres@127.0.0.1:5432}"
runs="${4:-3}"
work="${WORK:-$(mktemp -d)}"
mkdir -p "$work"
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
timed() { local label="$1"; shift; /usr/bin/time -f "$label: %e s wall, %U s user, %M KB peak" "$@" > /dev/null; }
load() { echo "  [$(date -u +%H:%M:%S) UTC, load $(cut -d' ' -f1-3 /proc/loadavg)]"; }
pgdb() { psql "$pg/postgres" -qc "DROP DATABASE IF EXISTS $1" -qc "CREATE DATABASE $1"; }

echo "before: $before"
echo "after:  $after"
if [ ! -d "$work/season" ]; then
    "$after" sample-data --out "$work/season" --seed 1 --workers 600 --fields 40 --days 180 --xlsx-weeks 0 > /dev/null
fi
if [ ! -f "$work/1m.csv" ]; then
    {
        echo "WorkerID,FieldID,Weight,Date,Time"
        for day in "$work"/season/checkins_*.csv; do tail -n +2 "$day"; done
    } | awk 'NR <= 1000001' > "$work/1m.csv"
fi
echo "1m.csv: $(($(wc -l < "$work/1m.csv") - 1)) check-in rows, $(du -h "$work/1m.csv" | cut -f1)"
nightly_src="$(ls "$work"/season/checkins_*.csv | tail -n 1)"
echo "nightly file: $(basename "$nightly_src"), $(($(wc -l < "$nightly_src") - 1)) rows"
load

[ -n "${SKIP_1M:-}" ] || {
echo "== 1 M check-ins into a fresh database (each run a new one)"
for run in $(seq "$runs"); do
    rm -f "$work"/floor.db*
    sqlite3 "$work/floor.db" "CREATE TABLE t (worker, field, weight, date, time);"
    timed "sqlite3 .import (floor) #$run" sqlite3 "$work/floor.db" ".mode csv" ".import --skip 1 $work/1m.csv t"
    for which in before after; do
        bin="${!which}"
        rm -f "$work/$which-1m.db"*
        "$bin" --database-url "sqlite://$work/$which-1m.db" user list > /dev/null  # migrated, empty
        timed "harvest import SQLite $which #$run" "$bin" --database-url "sqlite://$work/$which-1m.db" import "$work/1m.csv"
    done
    load
done
for run in $(seq "$runs"); do
    pgdb harvest_i14_floor
    psql "$pg/harvest_i14_floor" -qc "CREATE TABLE t (worker text, field text, weight text, date text, time text)"
    timed "psql copy (floor) #$run" psql "$pg/harvest_i14_floor" -qc "\\copy t FROM '$work/1m.csv' WITH (FORMAT csv, HEADER true)"
    for which in before after; do
        bin="${!which}"
        pgdb "harvest_i14_$which"
        "$bin" --database-url "$pg/harvest_i14_$which" user list > /dev/null
        timed "harvest import PostgreSQL $which #$run" "$bin" --database-url "$pg/harvest_i14_$which" import "$work/1m.csv"
    done
    load
done
}

echo "== the full season (1.58 M check-ins), then one nightly file with --replace and the model"
for which in before after; do
    bin="${!which}"
    rm -f "$work/$which-season.db"*
    timed "harvest import season folder SQLite $which" "$bin" --database-url "sqlite://$work/$which-season.db" import "$work/season"
    pgdb "harvest_i14_season_$which"
    timed "harvest import season folder PostgreSQL $which" "$bin" --database-url "$pg/harvest_i14_season_$which" import "$work/season"
done
load
for run in $(seq "$runs"); do
    # Other bytes each run (one tray 1 g heavier), or the import would see a file it knows.
    awk -v run="$run" -F, 'BEGIN { OFS = "," } NR == 2 { $3 = $3 + run } { print }' "$nightly_src" > "$work/nightly.csv"
    for which in before after; do
        bin="${!which}"
        cp "$work/nightly.csv" "$work/nightly-$which-$run.csv"
        timed "nightly --replace SQLite $which #$run" "$bin" --database-url "sqlite://$work/$which-season.db" import --replace "$work/nightly-$which-$run.csv"
        timed "nightly --replace PostgreSQL $which #$run" "$bin" --database-url "$pg/harvest_i14_season_$which" import --replace "$work/nightly-$which-$run.csv"
    done
    for which in before after; do
        bin="${!which}"
        timed "harvest model SQLite $which #$run" "$bin" --database-url "sqlite://$work/$which-season.db" model --json
        timed "harvest model PostgreSQL $which #$run" "$bin" --database-url "$pg/harvest_i14_season_$which" model --json
    done
    load
done
for db in floor before after season_before season_after; do
    psql "$pg/postgres" -qc "DROP DATABASE IF EXISTS harvest_i14_$db"
done
