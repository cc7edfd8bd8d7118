# Sourced by bench/postproc_links_bench.sh and bench/postproc_parts_bench.sh: their command line, the binaries,
# the synthetic parts of 2,000,000 particles in OUTDIR/data, the bench's 5,000 points and a timed tool run.

# pb_args DEFAULT_ROUNDS "$@": sets TOOL OUT ROUNDS OTHER GEN THIS NP POINTS, or exits (2: usage, 1: not built).
pb_args() {
    local rounds=$1
    shift
    local usage="usage: $0 measuretool|partvtk OUTDIR [ROUNDS] [OTHER_BINARY]"
    [[ $# -ge 2 && $# -le 4 ]] || { echo "$usage" >&2; exit 2; }
    [[ $1 == measuretool || $1 == partvtk ]] || { echo "$usage" >&2; exit 2; }
    local root build b
    root=$(cd "$(dirname "$0")/.." && pwd)
    build=${COAST_BUILD_DIR:-$root/build}
    TOOL=$1 OUT=$2 ROUNDS=${3:-$rounds} OTHER=${4:-}
    GEN=$build/tests/postproc/coast_postproc_bench_data
    THIS=$build/postproc/$TOOL
    for b in "$GEN" "$THIS" ${OTHER:+"$OTHER"}; do
        [[ -x $b ]] || { echo "$0: $b not built" >&2; exit 1; }
    done
    NP=2000000
    # The bench's grid of 5,000 points over the middle 80% of the tank (as postproc_bench.sh).
    POINTS=$(awk -v np="$NP" 'BEGIN { L = exp(log(np) / 3) * 0.01;
        printf "ptls[x=%g:%g:25,y=%g:%g:20,z=%g:%g:10]", 0.1 * L, 0.8 * L / 25, 0.1 * L, 0.8 * L / 20, 0.1 * L, 0.8 * L / 10 }')
    mkdir -p "$OUT"
    OUT=$(cd "$OUT" && pwd)
}

# pb_data NPARTS: OUTDIR/data holds NPARTS synthetic parts (generated when missing or of another count); sets DATA.
pb_data() {
    DATA=$OUT/data
    local stamp="$1 parts x $NP particles"
    if [[ ! -f $DATA/.bench_stamp || $(cat "$DATA/.bench_stamp") != "$stamp" ]]; then
        rm -rf "$DATA"
        "$GEN" gen "$DATA" "$1" "$NP"
        echo "$stamp" > "$DATA/.bench_stamp"
    fi
}

pb_now() { date +%s.%N; }
pb_secs() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", b - a }'; }

# pb_tool BINARY OUTDIR DIRDATA: the seconds of one run of the tool (measuretool at the points, partvtk's
# legacy .vtk only), after a sync, so no run pays for the writes of the one before.
pb_tool() {
    rm -rf "$2"
    sync
    local t0
    t0=$(pb_now)
    if [[ $TOOL == measuretool ]]; then
        "$1" -dirdata "$3" "-pointsdef:$POINTS" -savecsv "$2/P" -quiet
    else
        "$1" -dirdata "$3" -savevtk "$2/PartAll" -savexml:0 -quiet
    fi
    pb_secs "$t0" "$(pb_now)"
}
