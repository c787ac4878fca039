#!/usr/bin/env bash
# Scheduler benchmark: `tracs plan` over MovingAI scens and N values, one summary line each.
# usage: scripts/bench-plan.sh TRACS MAP SCEN_PREFIX "N1 N2 ..." "1 2 ..." [extra tracs plan args]
#   e.g. scripts/bench-plan.sh build/release/app/tracs \
#          /work/shared/benchmarks/movingai/warehouse-10-20-10-2-1.map \
#          /work/shared/benchmarks/movingai/warehouse-10-20-10-2-1-random- "100 500 1000" "1 2 3"
set -uo pipefail
tracs=$1; map=$2; prefix=$3; ns=$4; scens=$5; shift 5
solved=0; total=0
for n in $ns; do
  for s in $scens; do
    line=$("$tracs" plan --map "$map" --scen "$prefix$s.scen" -N "$n" "$@" 2>/dev/null)
    code=$?
    total=$((total + 1))
    [ $code -eq 0 ] && solved=$((solved + 1))
    echo "N=$n scen=$s exit=$code $line"
  done
done
echo "solved $solved of $total runs"
