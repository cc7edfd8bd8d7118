#!/usr/bin/env bash
# The coastal-forest flume of ../shared/docs/coastal-forest-case.md on the GPU: our gencase makes the case from an
# examples/forest_* definition, sphcore -gpu runs it (the case's TimeMax, 20 s, unless TMAX is given), and partstats
# prints the bore every second: front (99.9th percentile of fluid x), highest fluid z, kinetic energy, fluid count.
# Usage: [CELLMODE=half|full|third] [CELLSPLITX=N] gpu_forest.sh BIN_DIR DEF.xml WORK_DIR [TMAX]
set -euo pipefail
bin=$1 def=$2 work=$3 tmax=${4:-}
sph=${SPHCORE:-$bin/sphcore}
mkdir -p "$work"
"$bin/gencase" "$def" "$work/Forest" > "$work/gen.log"
dp=$(grep -o 'dp="[0-9.e-]*"' "$def" | head -1 | tr -dc '0-9.e-')
rm -rf "$work/out"
timeout "${COAST_BENCH_TIMEOUT:-560}" "$sph" -gpu "$work/Forest" "$work/out" ${tmax:+-tmax:$tmax} \
  ${CELLMODE:+-cellmode:$CELLMODE} ${CELLSPLITX:+-cellsplitx:$CELLSPLITX} > "$work/run.log" || { echo "forest: run failed or timed out"; tail -5 "$work/run.log"; }
grep -E '^Particles:|Backend|Domain|Steps of simulation|Simulated time|Excluded|Simulation runtime|Time per step|Particle-steps' \
  "$work/run.log"
grep -i 'warning' "$work/run.log" | head -3 || true
mass=$(awk -v dp="$dp" 'BEGIN{printf "%.10g", 1000*dp*dp*dp}')
echo "#part;time;fluid;frontx999;zmax;kinetic"
parts=$(ls "$work"/out/data/Part_*.bi4)
for f in $parts; do
  n=$(basename "$f" .bi4); n=$((10#${n#Part_}))
  [ $((n % 10)) -eq 0 ] || [ "$f" = "$(echo "$parts" | tail -1)" ] || continue
  "$bin/partstats" -mass:"$mass" "$f" | tail -1 | awk -F';' -v n="$n" '{printf "%d;%s;%s;%s;%s;%s\n", n, $2, $3, $5, $12, $6}'
done
