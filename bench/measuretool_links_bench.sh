#!/usr/bin/env bash
# measuretool with the bench's 5,000 points on "100 parts" that are 100 links to the 10 parts of
# bench/postproc_bench.sh (the same page-cache bytes, not 8.8 GB more memory), against reading them.
#
#   bench/measuretool_links_bench.sh OUTDIR [ROUNDS] [OTHER_MEASURETOOL]
#
# OUTDIR/data holds the 10 parts of 2,000,000 particles (generated when missing, as postproc_bench.sh does);
# OUTDIR/links the 100 links. Each round times, one after the other, the typed reader on the 100 parts
# (coast_postproc_bench_data read), this build's measuretool and, when given, another measuretool binary
# (e.g. an older build), so the figures of one round share the same minutes of a noisy machine. Prints
# seconds for the 100 parts, the ratio to the round's read and the load average before and after.
set -euo pipefail

[[ $# -ge 1 && $# -le 3 ]] || { echo "usage: $0 OUTDIR [ROUNDS] [OTHER_MEASURETOOL]" >&2; exit 2; }
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${COAST_BUILD_DIR:-$ROOT/build}
OUT=$1
ROUNDS=${2:-3}
OTHER=${3:-}
GEN=$BUILD/tests/postproc/coast_postproc_bench_data
MEASURE=$BUILD/postproc/measuretool
for b in "$GEN" "$MEASURE" ${OTHER:+"$OTHER"}; do
    [[ -x $b ]] || { echo "$0: $b not built" >&2; exit 1; }
done
NP=2000000
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
DATA=$OUT/data LINKS=$OUT/links
STAMP="10 parts x $NP particles"
if [[ ! -f $DATA/.bench_stamp || $(cat "$DATA/.bench_stamp") != "$STAMP" ]]; then
    rm -rf "$DATA"
    "$GEN" gen "$DATA" 10 "$NP"
    echo "$STAMP" > "$DATA/.bench_stamp"
fi
rm -rf "$LINKS"
mkdir -p "$LINKS"
ln -s ../data/Part_Head.ibi4 "$LINKS/Part_Head.ibi4"
for ((i = 0; i < 100; i++)); do
    ln -s "../data/$(printf 'Part_%04d.bi4' $((i % 10)))" "$LINKS/$(printf 'Part_%04d.bi4' "$i")"
done
# The bench's grid of 5,000 points over the middle 80% of the tank (as postproc_bench.sh).
POINTS=$(awk -v np="$NP" 'BEGIN { L = exp(log(np) / 3) * 0.01;
    printf "ptls[x=%g:%g:25,y=%g:%g:20,z=%g:%g:10]", 0.1 * L, 0.8 * L / 25, 0.1 * L, 0.8 * L / 20, 0.1 * L, 0.8 * L / 10 }')

now() { date +%s.%N; }
tool() {  # binary outdir: seconds
    rm -rf "$2"
    local t0 t1
    t0=$(now)
    "$1" -dirdata "$LINKS" "-pointsdef:$POINTS" -savecsv "$2/P" -quiet
    t1=$(now)
    awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }'
}
cat "$DATA"/Part_*.bi4 > /dev/null
echo "measuretool, 5,000 points, 100 parts (links to 10) of $NP particles in $OUT ($(stat -f -c %T "$DATA")), $(nproc) cores"
for ((r = 1; r <= ROUNDS; r++)); do
    load0=$(cut -d' ' -f1 /proc/loadavg)
    read -r _ _ tread _ < <("$GEN" read "$LINKS" 2>/dev/null)
    tnew=$(tool "$MEASURE" "$OUT/out_this")
    line=$(awk -v r="$r" -v tr="$tread" -v t="$tnew" 'BEGIN { printf "round %d: read %.3f s, this build %.3f s (%.2fx)", r, tr, t, t / tr }')
    if [[ -n $OTHER ]]; then
        told=$(tool "$OTHER" "$OUT/out_other")
        line+=$(awk -v tr="$tread" -v t="$told" 'BEGIN { printf ", other %.3f s (%.2fx)", t, t / tr }')
    fi
    echo "$line, load $load0..$(cut -d' ' -f1 /proc/loadavg)"
done
if [[ -n $OTHER ]]; then
    same=yes
    for f in "$OUT"/out_this/*.csv; do cmp -s "$f" "$OUT/out_other/$(basename "$f")" || same=no; done
    echo "CSVs the same bytes as the other binary's: $same"
fi
rm -rf "$OUT/out_this" "$OUT/out_other"
