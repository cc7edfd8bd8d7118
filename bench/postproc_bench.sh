#!/usr/bin/env bash
# Speed of partvtk and measuretool against just reading the Part files (the issue's bound: at most twice
# the read time), and against dd writing the same bytes to the same file system.
#
#   bench/postproc_bench.sh OUTDIR [NPARTS] [NPARTICLES]
#
# OUTDIR holds the generated parts (OUTDIR/data, kept and reused by later runs with the same size) and
# the tools' outputs (removed after each step), so the same script measures a disk (OUTDIR on it) and
# memory (OUTDIR under /dev/shm, tmpfs: no disk at all, only our CPU time and the kernel's copies).
# Default 10 parts of 2,000,000 particles (88 MB each in, 90 MB .vtk + ~52 MB .vtp out): about a minute
# on a 2-core machine, plus ~20 s the first time to generate the parts; outputs take ~1.5 GB at a time.
# Binaries from COAST_BUILD_DIR (default build/), which needs the tests (coast_postproc_bench_data).
# Every figure is per part: the total time of all parts divided by their number, so a tool's start,
# and the first touch of its buffers, are spread over the parts as in a real run.
#   read (page cache): the typed reader (postproc's readSnapshot) on the parts just read once (warm)
#   read (cold)      : the same after dropping these files from the page cache (dd iflag=nocache; not on tmpfs)
#   dd               : NPARTS files of the .vtk's size, without and with fdatasync, and with O_DIRECT
set -euo pipefail

usage() { echo "usage: $0 OUTDIR [NPARTS] [NPARTICLES]" >&2; exit 2; }
[[ $# -ge 1 && $# -le 3 ]] || usage
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${COAST_BUILD_DIR:-$ROOT/build}
OUT=$1
N=${2:-10}
NP=${3:-2000000}
GEN=$BUILD/tests/postproc/coast_postproc_bench_data
PARTVTK=$BUILD/postproc/partvtk
MEASURE=$BUILD/postproc/measuretool
for b in "$GEN" "$PARTVTK" "$MEASURE"; do
    [[ -x $b ]] || { echo "$0: $b not built (build the postproc tools and tests in $BUILD)" >&2; exit 1; }
done
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
DATA=$OUT/data

now() { date +%s.%N; }
say() { echo "[postproc_bench $(date +%H:%M:%S)] $*" >&2; }

# The parts: regenerated when the count or size differs.
STAMP="$N parts x $NP particles"
if [[ ! -f $DATA/.bench_stamp || $(cat "$DATA/.bench_stamp") != "$STAMP" ]]; then
    say "generating $STAMP in $DATA"
    rm -rf "$DATA"
    "$GEN" gen "$DATA" "$N" "$NP"
    echo "$STAMP" > "$DATA/.bench_stamp"
fi
say "machine: $(nproc) cores, $(uptime | sed 's/.*load/load/')"
LOAD_START=$(cut -d' ' -f1-3 /proc/loadavg)

declare -a ROWS
row() {  # name seconds-total bytes-moved
    ROWS+=("$1|$2|$3")
}

# Reads: warm twice (the first may still pull from disk), then cold.
cat "$DATA"/Part_*.bi4 > /dev/null
say "read (page cache)"
"$GEN" read "$DATA" > /dev/null 2>&1
read -r _ _ T_READ BYTES_IN < <("$GEN" read "$DATA" 2>/dev/null)
row "read (page cache)" "$T_READ" "$BYTES_IN"
FSTYPE=$(stat -f -c %T "$DATA")
if [[ $FSTYPE != tmpfs && $FSTYPE != ramfs ]]; then  # tmpfs files live in the page cache: no cold read
    say "read (cold: files dropped from the page cache)"
    for f in "$DATA"/Part_*.bi4; do dd if="$f" iflag=nocache count=0 status=none; done
    read -r _ _ T_COLD _ < <("$GEN" read "$DATA" 2>/dev/null)
    row "read (cold)" "$T_COLD" "$BYTES_IN"
    cat "$DATA"/Part_*.bi4 > /dev/null  # warm again for the tools
fi

POINTS=$(awk -v np="$NP" 'BEGIN { L = exp(log(np) / 3) * 0.01;
    printf "ptls[x=%g:%g:25,y=%g:%g:20,z=%g:%g:10]", 0.1 * L, 0.8 * L / 25, 0.1 * L, 0.8 * L / 20, 0.1 * L, 0.8 * L / 10 }')

run_tool() {  # name outdir command...
    local name=$1 dir=$2
    shift 2
    rm -rf "$dir"
    say "$name"
    local t0 t1
    t0=$(now)
    "$@"
    t1=$(now)
    local bytes
    bytes=$(du -sb "$dir" | cut -f1)
    row "$name" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')" "$bytes"
    LAST_DIR=$dir
}

run_tool "partvtk .vtk" "$OUT/vtk" "$PARTVTK" -dirdata "$DATA" -savevtk "$OUT/vtk/PartAll" -savexml:0
VTK_SIZE=$(stat -c %s "$OUT"/vtk/PartAll_*.vtk | head -1)
rm -rf "$OUT/vtk"
run_tool "partvtk .vtk+.vtp+.pvd" "$OUT/vtkx" "$PARTVTK" -dirdata "$DATA" -savevtk "$OUT/vtkx/PartAll"
rm -rf "$OUT/vtkx"
run_tool "measuretool 5000 points" "$OUT/measure" "$MEASURE" -dirdata "$DATA" "-pointsdef:$POINTS" -savecsv "$OUT/measure/Points"
rm -rf "$OUT/measure"

dd_files() {  # name dd-flags...
    local name=$1
    shift
    rm -rf "$OUT/dd"
    mkdir -p "$OUT/dd"
    say "$name"
    local t0 t1 mb=$(((VTK_SIZE + 1048575) / 1048576))
    t0=$(now)
    for ((i = 0; i < N; i++)); do dd if=/dev/zero of="$OUT/dd/f$i" bs=1M count="$mb" status=none "$@"; done
    t1=$(now)
    row "$name" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')" "$((N * mb * 1048576))"
    rm -rf "$OUT/dd"
}
dd_files "dd .vtk size (no sync)"
dd_files "dd .vtk size (fdatasync)" conv=fdatasync
# partvtk writes its .vtk with O_DIRECT where the file system takes it: the same way, where dd can.
if dd if=/dev/zero of="$OUT/.ddprobe" bs=4096 count=1 oflag=direct status=none 2>/dev/null; then
    dd_files "dd .vtk size (O_DIRECT)" oflag=direct
fi
rm -f "$OUT/.ddprobe"

echo
echo "postproc_bench: $N parts x $NP particles ($((BYTES_IN / N / 1000000)) MB per Part file in, .vtk $((VTK_SIZE / 1000000)) MB), OUTDIR $OUT ($FSTYPE)"
echo "load average at start $LOAD_START, at end $(cut -d' ' -f1-3 /proc/loadavg); $(nproc) cores"
printf "%-26s %10s %10s %12s\n" "step" "s/part" "x read" "MB/s"
for r in "${ROWS[@]}"; do
    IFS='|' read -r name t bytes <<< "$r"
    awk -v name="$name" -v t="$t" -v b="$bytes" -v n="$N" -v rd="$T_READ" 'BEGIN {
        printf "%-26s %10.3f %10.2f %12.0f\n", name, t / n, t / rd, b / t / 1e6 }'
done
echo "(x read: against the page-cache read; MB/s: bytes read (reads) or written (tools, dd) per second)"
