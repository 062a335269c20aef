#!/usr/bin/env bash
# Every JSON document the product prints, written to a folder, so that a refactor can show its
# outputs are byte for byte the same: the commands' --json (sample-data, model, plan by rr3 and
# opt, plan --list and --show, simulate for a planned team and a scenario, simulate --store,
# robots for a planned team and Peng's block under every policy, evaluate, status), the export
# CSV, and the API's JSON (plans, a plan, every team of it, stats, workers) from a running
# server. Instants and the sample writer's own timing are blanked; everything else is as printed.
# Not a test: run it by hand with two binaries and compare the folders.
#
#   scripts/json-outputs.sh OLD_BINARY old/ && scripts/json-outputs.sh NEW_BINARY new/
#   diff -r old new
#
# A small season (60 workers, 6 fields, 3 team leaders, 15 days) on SQLite in the folder.
# Needs curl. PORT (default 4180) is where the server listens while the API is read.
set -uo pipefail
[ $# -eq 2 ] || { echo "usage: scripts/json-outputs.sh BINARY OUT_DIR" >&2; exit 2; }
command -v curl > /dev/null || { echo "json-outputs: needs curl (apt-get install curl)" >&2; exit 2; }
harvest="$(realpath "$1")"
out="$2"
port="${PORT:-4180}"
rm -rf "$out"
mkdir -p "$out"
cd "$out"
export DATABASE_URL="sqlite://$PWD/harvest.db"
date=2026-05-12
run() { local name=$1; shift; "$harvest" "$@" > "$name" 2>&1; echo "exit $?" >> "$name"; }
run sample.json sample-data --out season --workers 60 --fields 6 --team-leaders 3 --days 15 --xlsx-weeks 0 --json
run import.txt import season
run model.json model --json
run plan_rr3.json plan --date "$date" --method rr3 --json
run plan_opt.json plan --date 2026-05-11 --method opt --opt-budget-ms 60000 --json
run plan_list.json plan --list --json
run plan_show.json plan --show 1 --json
leader=$(sed -n 's/.*"team_leader":"\([^"]*\)".*/\1/p' plan_rr3.json | head -1)
run simulate_team.json simulate --plan-date "$date" --team "$leader" --seeds 2 --json
run simulate_store.json simulate --plan-date "$date" --team "$leader" --seeds 2 --store --json
run plan_show_stored.json plan --show 1 --json
run simulate_small.json simulate --scenario small-field --seeds 3 --json
run robots_team.json robots --plan-date "$date" --team "$leader" --runs 3 --robots 2,4 --json
run robots_peng.json robots --scenario peng-2021 --runs 3 --robots 4,6 --policy manual,srpt,bab,reactive --fr 0.8 --json
run robots_msa.json robots --scenario peng-2021 --runs 2 --robots 4 --policy msa --fr 0.9 --scenarios 3 --json
run evaluate.json evaluate --from 2026-05-05 --to "$date" --json
run status.json status --json
run publish.json plan --date "$date" --publish --json
run export.txt export --date "$date" --out export.csv
"$harvest" user add --login json-outputs --role manager > /dev/null 2>&1
token=$("$harvest" user token --login json-outputs --name json-outputs 2> /dev/null | grep -oE '[A-Za-z0-9_-]{40,}' | head -1)
"$harvest" serve --bind "127.0.0.1:$port" > serve.log 2>&1 &
server=$!
trap 'kill $server 2> /dev/null' EXIT
for _ in $(seq 100); do curl -s -o /dev/null "http://127.0.0.1:$port/healthz" && break; sleep 0.1; done
for path in /api/v1/plans /api/v1/plans/1 /api/v1/plans/2 /api/v1/plans/1/teams/0 /api/v1/plans/1/teams/1 \
    /api/v1/plans/1/teams/2 /api/v1/plans/2/teams/0 /api/v1/stats /api/v1/workers; do
    curl -s -H "Authorization: Bearer $token" "http://127.0.0.1:$port$path" > "api$(echo "${path#/api/v1}" | tr '/' '_').json"
done
rm -rf season harvest.db* serve.log
sed -i -E 's/[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9:.]+(Z|[+-][0-9:]+)/INSTANT/g; s/"seconds": [0-9.]+/"seconds": X/' ./*
ls
