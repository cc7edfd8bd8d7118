#!/usr/bin/env bash
# CPU speed of sphcore on the real GenCase's coarse dam break (17,446 particles, 0.3 s), the case DualSPHysics's
# own CPU figure in ../shared/reference/perf.md was measured on, with the error against DualSPHysics's run.
# With FULL=1 it also runs the full-resolution CaseDambreak (171,496 particles, GenCase's own Case.bi4 from
# dambreak_full, unpacked with xz) for 0.02 s of simulated time.
# CELLMODE=half|full picks the neighbour cells (sphcore -cellmode).
# Usage: [FULL=1] [CELLMODE=half|full] bench/cpu_bench.sh [BUILD_DIR] [THREADS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
threads=${2:-$(nproc)}
ref=$root/../shared/reference/dambreak_coarse
[ -d "$ref" ] || { echo "cpu_bench: $ref is absent"; exit 77; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
OMP_NUM_THREADS=$threads "$build/sphcore/sphcore" -cpu "$ref/CaseDambreakCoarse" "$out" ${CELLMODE:+-cellmode:$CELLMODE} > "$out/log"
steps=$(grep 'Steps of simulation' "$out/log" | awk -F': ' '{print $2}')
rt=$(grep 'Simulation runtime' "$out/log" | awk -F': ' '{print $2}' | awk '{print $1}')
pps=$(grep 'Particle-steps per second' "$out/log" | awk -F': ' '{print $2}')
ours=$("$build/tools/partstats" -mass:0.008 "$out/data/Part_0003.bi4" | tail -1)
theirs=$("$build/tools/partstats" -mass:0.008 "$ref/data/Part_0003.bi4" | tail -1)
fo=$(echo "$ours" | cut -d';' -f5) ft=$(echo "$theirs" | cut -d';' -f5)
ko=$(echo "$ours" | cut -d';' -f6) kt=$(echo "$theirs" | cut -d';' -f6)
printf 'case CaseDambreakCoarse dp 0.02, 17446 particles, 0.3 s, %s threads\n' "$threads"
printf 'steps %s  simulation runtime %s s  particle-steps/s %s  (DualSPHysics 5.4: 1503 steps, 4.85e5 on 2 threads)\n' "$steps" "$rt" "$pps"
awk -v fo="$fo" -v ft="$ft" -v ko="$ko" -v kt="$kt" 'BEGIN{printf "front (99.9%%) at 0.3 s: %.4f m vs DualSPHysics %.4f m (%+.1f%%); kinetic energy %.3f vs %.3f J (%+.1f%%)\n", fo, ft, 100*(fo-ft)/ft, ko, kt, 100*(ko-kt)/kt}'
if [ "${FULL:-0}" = 1 ]; then
  full=$root/../shared/reference/dambreak_full
  mkdir -p "$out/full"
  xz -dc "$full/CaseDambreak.bi4.xz" > "$out/full/CaseDambreak.bi4"
  cp "$full/CaseDambreak.xml" "$out/full/"
  OMP_NUM_THREADS=$threads "$build/sphcore/sphcore" -cpu "$out/full/CaseDambreak" "$out/full/run" -tmax:0.02 -tout:0.02 ${CELLMODE:+-cellmode:$CELLMODE} > "$out/full/log"
  printf 'case CaseDambreak (full) dp 0.0085, 171496 particles, 0.02 s: steps %s  simulation runtime %s s  particle-steps/s %s\n' \
    "$(grep 'Steps of simulation' "$out/full/log" | awk -F': ' '{print $2}')" \
    "$(grep 'Simulation runtime' "$out/full/log" | awk -F': ' '{print $2}' | awk '{print $1}')" \
    "$(grep 'Particle-steps per second' "$out/full/log" | awk -F': ' '{print $2}')"
fi
