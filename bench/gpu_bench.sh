#!/usr/bin/env bash
# GPU speed of sphcore on the 3-D dam break at four resolutions (the sizes and simulated times of
# ../shared/reference/perf.md), printing particles, steps, ms per step, particle-steps/s and the front
# position, so speed and result are read together.
# Usage: [CELLMODE=half|full] [SIZES="dp:tmax ..."] [SPHCORE=binary] gpu_bench.sh BIN_DIR WORK_DIR [CASE_GENERATOR]
#   CASE_GENERATOR: "box" (default) or "gencase:DEF.xml"; a case already generated in WORK_DIR is reused.
set -euo pipefail
bin=$1 work=$2 gen=${3:-box}
sph=${SPHCORE:-$bin/sphcore}
mkdir -p "$work"
printf '%-8s %-10s %-7s %-10s %-12s %-10s %-9s\n' dp particles steps ms/step pstep/s front_m rt_s
for spec in ${SIZES:-0.0085:0.1 0.0047:0.05 0.003:0.03 0.0019:0.015}; do
  dp=${spec%%:*} tmax=${spec##*:}
  d=$work/dp$dp
  mkdir -p "$d"
  if [ "$gen" = box ]; then
    case=$d/Dambreak
    [ -f "$case.bi4" ] || "$bin/dambreak_box" "$dp" "$d" > "$d/gen.log"
  else
    case=$d/CaseDambreak
    [ -f "$case.bi4" ] || "$bin/gencase" "${gen#gencase:}" "$d/CaseDambreak" "-dp:$dp" > "$d/gen.log"
  fi
  rm -rf "$d/out"
  timeout "${COAST_BENCH_TIMEOUT:-300}" "$sph" -gpu "$case" "$d/out" "-tmax:$tmax" "-tout:$tmax" \
    ${CELLMODE:+-cellmode:$CELLMODE} > "$d/run.log" || { echo "dp $dp: run failed or timed out"; tail -3 "$d/run.log"; continue; }
  np=$(grep -m1 '^Particles:' "$d/run.log" | awk '{print $2}')
  steps=$(grep 'Steps of simulation' "$d/run.log" | awk -F': ' '{print $2}')
  ms=$(grep 'Time per step' "$d/run.log" | awk -F': ' '{print $2}' | awk '{print $1}')
  pps=$(grep 'Particle-steps per second' "$d/run.log" | awk -F': ' '{print $2}')
  rt=$(grep 'Simulation runtime' "$d/run.log" | awk -F': ' '{print $2}' | awk '{print $1}')
  last=$(ls "$d"/out/data/Part_*.bi4 | tail -1)
  mass=$(awk -v dp="$dp" 'BEGIN{printf "%.10g", 1000*dp*dp*dp}')
  front=$("$bin/partstats" -mass:$mass "$last" | tail -1 | cut -d';' -f5)
  printf '%-8s %-10s %-7s %-10s %-12s %-10s %-9s\n' "$dp" "$np" "$steps" "$ms" "$pps" "$front" "$rt"
done
