#!/bin/sh
# compare_centerline.sh OUT_DIR [RUNS]: plans every shipped scenario with both leg planners
# (duo plan --centerline grid|ompl) RUNS times (default 3), checks each plan with duo check
# and prints one line per plan: scenario, method, run, exit status, cost terms, times and the
# robots' turns (plan_turns.py). docs/planner.md, "Centerline: grid Dijkstra vs OMPL", has the
# table this gives. Scenarios whose net is "auto" are planned at a fixed length (below): the
# OMPL centerline is planned again for every length the net search tries.
set -eu
out=${1:?usage: compare_centerline.sh OUT_DIR [RUNS]}
runs=${2:-3}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
duo=${DUO:-$root/build/bin/duo}
scenarios=${SCENARIOS:-$root/../shared/scenarios}
mkdir -p "$out"
# scenario:net length ("" keeps the scenario's fixed length)
cases="open-3: corridor-6: lab-8:1.45 mapped-5:1.45 paper-sim:2.32"
for method in ${METHODS:-grid ompl}; do
  for c in $cases; do
    name=${c%%:*}
    net=${c#*:}
    r=1
    while [ "$r" -le "$runs" ]; do
      plan="$out/$name-$method-$r.json"
      set -- "$scenarios/$name.yaml" --out "$plan" --centerline "$method"
      [ -n "$net" ] && set -- "$@" --net-length "$net"
      status=0
      nice -n 10 "$duo" --log-level warn plan "$@" >"$out/$name-$method-$r.txt" 2>&1 || status=$?
      check=-
      if [ -s "$plan" ] && [ "$status" -ne 2 ]; then
        check=0
        "$duo" check "$scenarios/$name.yaml" "$plan" >/dev/null 2>&1 || check=$?
        cost=$(jq -r '[.cost.total, .cost.smooth, .cost.dist, .cost.obs, .cost.expansion,
                       .timing_s.total, .timing_s.centerline] | map(. * 1000 | round / 1000)
                      | join(" ")' "$plan")
        turns=$(python3 "$here/plan_turns.py" "$plan" | cut -d';' -f3-)
      else
        cost=$(head -1 "$out/$name-$method-$r.txt")
        turns=
      fi
      echo "$name $method $r exit=$status check=$check | $cost |$turns"
      r=$((r + 1))
    done
  done
done
