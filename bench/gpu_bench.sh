#!/usr/bin/env bash
# GPU speed of sphcore on the 3-D dam break at four resolutions (the sizes and simulated times of
# ../shared/reference/perf.md) and, with FOREST=DEF.xml, on a coastal-forest flume at dp 0.1 and 0.06 for a fixed
# simulated time. Prints per run: particles, steps, ms per step, particle-steps/s, GPU memory, and the result
# (dam break: front x; forest: bore front x and highest fluid z), so speed and result are read together.
# Usage: [CELLMODE=half|full|third] [CELLSPLITX=N] [SIZES="dp:tmax ..."] [SPHCORE=binary] [BACKEND=-gpu|-cpu]
#        [FOREST=examples/forest_rectilinear/ForestRectilinear_Def.xml] [FOREST_DPS="0.1 0.06"] [FOREST_TMAX=1]
#        gpu_bench.sh BIN_DIR WORK_DIR [CASE_GENERATOR]
#   CASE_GENERATOR: "box" (default) or "gencase:DEF.xml"; a case already generated in WORK_DIR is reused.
#   BACKEND=-cpu with small SIZES and FOREST_TMAX runs the same script on a machine without a GPU (a smoke test).
set -euo pipefail
bin=$1 work=$2 gen=${3:-box}
sph=${SPHCORE:-$bin/sphcore}
backend=${BACKEND:--gpu}
mkdir -p "$work"
row() { printf '%-10s %-8s %-10s %-7s %-10s %-12s %-9s %-10s %-9s\n' "$@"; }
# run CASE OUTDIR TMAX: the run's log fields as "particles steps ms pstep/s MB runtime"
run() {
  rm -rf "$2"
  timeout "${COAST_BENCH_TIMEOUT:-300}" "$sph" $backend "$1" "$2" "-tmax:$3" "-tout:$3" \
    ${CELLMODE:+-cellmode:$CELLMODE} ${CELLSPLITX:+-cellsplitx:$CELLSPLITX} > "$2.log" || { echo "$1: run failed or timed out" >&2; tail -3 "$2.log" >&2; return 1; }
  local log=$2.log np bpp
  np=$(grep -m1 '^Particles:' "$log" | awk '{print $2}')
  bpp=$(grep -m1 'memory per particle' "$log" | sed 's/.*memory per particle \([0-9]*\) bytes.*/\1/')
  echo "$np" \
    "$(grep 'Steps of simulation' "$log" | awk -F': ' '{print $2}')" \
    "$(grep 'Time per step' "$log" | awk -F': ' '{print $2}' | awk '{print $1}')" \
    "$(grep 'Particle-steps per second' "$log" | awk -F': ' '{print $2}')" \
    "$(awk -v n="$np" -v b="$bpp" 'BEGIN{printf "%.0f", n*b/1e6}')" \
    "$(grep 'Simulation runtime' "$log" | awk -F': ' '{print $2}' | awk '{print $1}')"
}
row case dp particles steps ms/step pstep/s GPU_MB result rt_s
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
  r=$(run "$case" "$d/out" "$tmax") || continue
  read -r np steps ms pps mb rt <<< "$r"
  last=$(ls "$d"/out/data/Part_*.bi4 | tail -1)
  mass=$(awk -v dp="$dp" 'BEGIN{printf "%.10g", 1000*dp*dp*dp}')
  front=$("$bin/partstats" -mass:$mass "$last" | tail -1 | cut -d';' -f5)
  row dambreak "$dp" "$np" "$steps" "$ms" "$pps" "$mb" "x=$front" "$rt"
done
[ -n "${FOREST:-}" ] || exit 0
for dp in ${FOREST_DPS:-0.1 0.06}; do
  d=$work/forest$dp
  mkdir -p "$d"
  [ -f "$d/Forest.bi4" ] || "$bin/gencase" "$FOREST" "$d/Forest" "-dp:$dp" > "$d/gen.log"
  r=$(run "$d/Forest" "$d/out" "${FOREST_TMAX:-1}") || continue
  read -r np steps ms pps mb rt <<< "$r"
  last=$(ls "$d"/out/data/Part_*.bi4 | tail -1)
  mass=$(awk -v dp="$dp" 'BEGIN{printf "%.10g", 1000*dp*dp*dp}')
  stats=$("$bin/partstats" -mass:$mass "$last" | tail -1)
  row forest "$dp" "$np" "$steps" "$ms" "$pps" "$mb" "x=$(echo "$stats" | cut -d';' -f5),z=$(echo "$stats" | cut -d';' -f12)" "$rt"
done
