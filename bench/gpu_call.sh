#!/usr/bin/env bash
# One device call that measures what a session changed: the GPU tests of the newest tree, its 0.9 M and 12.6 M dam
# breaks, ncu per kernel, 0.17 M, the trees against each other per cell shape at 0.9 M, the forest's 20 s, 3.3 M,
# the phases of a step and the SASS. Run on the device machine from the repository root, with .devrun carried
# (bench/gpu_stage.sh packs each tree; the first packed with -tools). Each section is skipped, and says so, when the
# time left under BUDGET seconds is too short for it, so a call never outlives its limit; results land in $OUT.
#   TREES="old new" [BUDGET=570] [BEST="half 1"] [TESTS_S=170] [TEST_TREE=last] [SHAPES="half 1,third 2"]
#     [SWEEP="dp:tmax ..." [SWEEP_REPS=1]] [NCU_LIGHT="tree ..."] [NO_NCU=1] [NCU_S=120] [NCU_SRC=1]
#     [NO_FOREST=1] [FOREST_TREES="tree ..."] [DEF=.devrun/def/CaseDambreak_Def.xml]
#     [COAST_DEVRUN=.devrun] [COAST_CALL_WORK=/tmp/coast_call] bash bench/gpu_call.sh
# The last tree of TREES is the one tested, profiled and run at the large sizes; the first is the baseline.
# SWEEP times every tree at each size instead of the fixed sizes; NCU_LIGHT profiles one launch of the mirrored
# pass per tree named; NCU_SRC adds its per-instruction counters; FOREST_TREES runs the forest's 20 s for each.
# Call it as: run(command="TREES='old new' bash bench/gpu_call.sh", carry=[".devrun/old.tar.xz", ".devrun/new.tar.xz",
# ".devrun/def"]), with the trees packed by bench/gpu_stage.sh (which also copies the dam break's definition).
set -u
T0=$(date +%s)
BUDGET=${BUDGET:-570}
read -r -a trees <<< "${TREES:?TREES: the packed trees, baseline first}"
DEVRUN=${COAST_DEVRUN:-.devrun}
for t in "${trees[@]}"; do
  [ -f "$DEVRUN/$t.tar.xz" ] || { echo "gpu_call.sh: $DEVRUN/$t.tar.xz missing (bench/gpu_stage.sh $t BUILD)" >&2; exit 2; }
done
: "${OUT:?OUT: the folder the results go to (the device tool sets it)}"
base=${trees[0]} top=${trees[${#trees[@]}-1]}
tested=${TEST_TREE:-$top}
left() { echo $((BUDGET - ($(date +%s) - T0))); }
need() { [ "$(left)" -ge "$1" ] || { echo "SKIP $2 ($(left) s left)" | tee -a "$OUT/summary.txt"; return 1; }; }
R=$PWD
work=${COAST_CALL_WORK:-/tmp/coast_call}
C=$work/trees L=$work/logs W=$work/w
mkdir -p $C $L $W
for t in "${trees[@]}"; do tar xJf "$DEVRUN/$t.tar.xz" -C $C || exit 1; done
export LD_LIBRARY_PATH=$C/$base/lib
DEF=${DEF:-$DEVRUN/def/CaseDambreak_Def.xml}
nvidia-smi --query-gpu=name,clocks.sm,clocks.max.sm,temperature.gpu,power.draw --format=csv | tee "$OUT/summary.txt"
( cuobjdump -sass $C/$top/bin/sphcore > $work/sass.txt 2>&1; gzip -c $work/sass.txt > "$OUT/sass_$top.txt.gz" ) &
bench() {  # bench TREE LABEL CELLMODE SPLITX SIZES [TIMEOUT]
  SPHCORE=$C/$1/bin/sphcore CELLMODE=$3 CELLSPLITX=$4 SIZES=$5 COAST_BENCH_TIMEOUT=${6:-200} \
    bash "$R/bench/gpu_bench.sh" $C/$base/bin $W "gencase:$DEF" 2>&1 | grep dambreak | sed "s/^/$1 $2 /" |
    tee -a "$OUT/summary.txt"
}
if need 250 tests; then
  timeout "${TESTS_S:-170}" $C/$tested/bin/sphcore_gpu_tests > $L/gputests.log 2>&1
  echo "gpu tests of $tested: rc=$?" >> "$OUT/summary.txt"
  grep -E "^\[  (PASSED|FAILED|SKIPPED) |front|FAILED" $L/gputests.log | tee -a "$OUT/summary.txt" | tail -30
fi
# What no earlier call measured comes first: the newest tree at 0.9 M (which also makes ncu's case), at 12.6 M
# with the best cells, ncu, 0.17 M; then the trees against each other, the forest and the rest.
read -r bestMode bestSplit <<< "${BEST:-half 1}"
best() { bench "$1" "${bestMode}x$bestSplit" "$bestMode" "$bestSplit" "$2" ${3:-}; }  # best TREE dp:tmax [TIMEOUT]
fixed() { [ -z "${SWEEP:-}" ]; }  # the fixed sizes run only without a sweep
# SWEEP="dp:tmax ...": every tree at each size in turn (SWEEP_REPS rounds), before anything else is measured.
for rep in $(seq "${SWEEP_REPS:-1}"); do
  for spec in ${SWEEP:-}; do
    for t in "${trees[@]}"; do need 30 "sweep $t $spec" && best "$t" "$spec"; done
  done
done
if fixed && need 60 0.9M; then best "$top" 0.0047:0.05; fi
if fixed && need 80 12.6M; then best "$top" 0.0019:0.015 70; fi
# NCU_LIGHT="tree ...": one launch of the mirrored pass per tree, its speed of light, launch shape and caches.
for t in ${NCU_LIGHT:-}; do
  need 30 "ncu-light $t" || break
  timeout 25 ncu --clock-control none --kernel-name regex:interactMirrored --launch-skip 20 --launch-count 1 \
    --section SpeedOfLight --section LaunchStats --section Occupancy --section MemoryWorkloadAnalysis \
    $C/$t/bin/sphcore -gpu $W/dp0.0047/CaseDambreak $work/ncul_$t -tmax:0.002 -tout:0.002 > $L/ncu_light_$t.txt 2>&1
  grep -E "Duration|L1/TEX Hit|L2 Cache Throughput|Shared Memory Configuration|Registers Per|Achieved Occupancy" \
    $L/ncu_light_$t.txt | sed "s/^/ncu $t /" >> "$OUT/summary.txt"
done
NCU_S=${NCU_S:-120}
if [ -z "${NO_NCU:-}" ] && need $((NCU_S + 20)) ncu; then
  timeout "$NCU_S" ncu --clock-control none --launch-skip 300 --launch-count 22 --section SpeedOfLight \
    --section LaunchStats --section Occupancy --section ComputeWorkloadAnalysis --section MemoryWorkloadAnalysis \
    --section WarpStateStats --section InstructionStats --section SchedulerStats --section MemoryWorkloadAnalysis_Tables \
    $C/$top/bin/sphcore -gpu $W/dp0.0047/CaseDambreak $work/ncuout -tmax:0.004 -tout:0.004 > $L/ncu.txt 2>&1
  echo "ncu rc=$?" >> "$OUT/summary.txt"
fi
# Per-instruction counters of the mirrored pass (stall samples, lanes executing): where in the loops its time goes.
if [ -n "${NCU_SRC:-}" ] && need 70 ncu-source; then
  timeout 60 ncu --clock-control none --kernel-name regex:interactMirrored --launch-skip 20 --launch-count 1 \
    --section SourceCounters --section WarpStateStats --section InstructionStats -o $work/src -f \
    $C/$top/bin/sphcore -gpu $W/dp0.0047/CaseDambreak $work/ncusrcout -tmax:0.004 -tout:0.004 > $L/ncu_src.log 2>&1
  echo "ncu source rc=$?" >> "$OUT/summary.txt"
  ncu -i $work/src.ncu-rep --page source --csv --print-source sass 2> $L/ncu_src_page.err | gzip > "$OUT/ncu_source_$top.csv.gz"
  ncu -i $work/src.ncu-rep --page details > $L/ncu_src_details.txt 2>&1
fi
if fixed && need 40 0.17M; then best "$top" 0.0085:0.1; fi
IFS=, read -r -a SHAPES <<< "${SHAPES:-half 1,half 2,third 1,third 2}"
if fixed && need 120 shapes; then
  for rep in ${REPS:-1}; do
    for s in "${SHAPES[@]}"; do
      set -- $s
      for t in "${trees[@]}"; do bench "$t" "$1x$2" "$1" "$2" 0.0047:0.05; done
    done
  done
fi
for ft in ${FOREST_TREES:-$top}; do
  [ -z "${NO_FOREST:-}" ] && need 150 "forest $ft" || break
  SPHCORE=$C/$ft/bin/sphcore FOREST=$R/examples/forest_rectilinear/ForestRectilinear_Def.xml FOREST_DPS=0.1 \
    FOREST_TMAX=20 SIZES=" " COAST_BENCH_TIMEOUT=170 bash "$R/bench/gpu_bench.sh" $C/$base/bin $W "gencase:$DEF" 2>&1 |
    grep -v "^case" | sed "s/^/$ft forest20 /" | tee -a "$OUT/summary.txt"
  tail -25 $W/forest0.1/out/Run.out > $L/forest20_runout_tail_$ft.txt 2>/dev/null
done
if fixed && need 50 3.3M; then best "$base" 0.003:0.03; best "$top" 0.003:0.03; fi
if need 25 phases; then
  for t in "$base" "$top"; do
    COAST_GPU_PHASES=1 $C/$t/bin/sphcore -gpu $W/dp0.0047/CaseDambreak $work/ph_$t -tmax:0.05 -tout:0.05 > $L/phases_$t.log 2>&1
    { echo "phases $t:"; grep -A14 "GPU phases" $L/phases_$t.log; } >> "$OUT/summary.txt"
  done
fi
if fixed && need 45 12.6M; then best "$base" 0.0019:0.015 40; fi
wait
tar czf "$OUT/logs.tar.gz" -C $work logs
echo "elapsed $(( $(date +%s) - T0 )) s" | tee -a "$OUT/summary.txt"
