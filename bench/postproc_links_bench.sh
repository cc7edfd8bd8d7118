#!/usr/bin/env bash
# measuretool (with the bench's 5,000 points) or partvtk (legacy .vtk only) on "100 parts" that are 100 links
# to the 10 parts of bench/postproc_bench.sh (the same page-cache bytes, not 8.8 GB more memory), against
# reading them: the issue's case of 100 parts of 2 M particles.
#
#   bench/postproc_links_bench.sh measuretool|partvtk OUTDIR [ROUNDS] [OTHER_BINARY]
#
# OUTDIR/data holds the 10 parts of 2,000,000 particles (generated when missing, as postproc_bench.sh does);
# OUTDIR/links the 100 links. Each round times, one after the other, the typed reader on the 100 parts
# (coast_postproc_bench_data read), this build's tool and, when given, another binary of the same tool (e.g. an
# older build), so the figures of one round share the same minutes of a noisy machine. Prints seconds for the
# 100 parts, the ratio to the round's read and the load average before and after. partvtk writes 9 GB into
# OUTDIR per run (removed after it); each run starts after a sync, so no run pays for the one before.
set -euo pipefail

source "$(dirname "$0")/postproc_bench_common.sh"
pb_args 3 "$@"
pb_data 10
LINKS=$OUT/links
rm -rf "$LINKS"
mkdir -p "$LINKS"
ln -s ../data/Part_Head.ibi4 "$LINKS/Part_Head.ibi4"
for ((i = 0; i < 100; i++)); do
    ln -s "../data/$(printf 'Part_%04d.bi4' $((i % 10)))" "$LINKS/$(printf 'Part_%04d.bi4' "$i")"
done
keep() {  # the first 10 .vtk of this build's run, to compare with the other's; the rest removed (9 GB)
    rm -rf "$OUT/kept"
    mkdir -p "$OUT/kept"
    for ((i = 0; i < 10; i++)); do mv "$1/$(printf 'PartAll_%04d.vtk' "$i")" "$OUT/kept/"; done
    rm -rf "$1"
}
tool() { pb_tool "$1" "$2" "$LINKS"; }
cat "$DATA"/Part_*.bi4 > /dev/null
what="measuretool, 5,000 points"
[[ $TOOL == partvtk ]] && what="partvtk, legacy .vtk only"
echo "$what, 100 parts (links to 10) of $NP particles in $OUT ($(stat -f -c %T "$DATA")), $(nproc) cores"
for ((r = 1; r <= ROUNDS; r++)); do
    load0=$(cut -d' ' -f1 /proc/loadavg)
    read -r _ _ tread _ < <("$GEN" read "$LINKS" 2>/dev/null)
    tnew=$(tool "$THIS" "$OUT/out_this")
    line=$(awk -v r="$r" -v tr="$tread" -v t="$tnew" 'BEGIN { printf "round %d: read %.3f s, this build %.3f s (%.2fx)", r, tr, t, t / tr }')
    if [[ -n $OTHER ]]; then
        [[ $TOOL == partvtk ]] && keep "$OUT/out_this"
        told=$(tool "$OTHER" "$OUT/out_other")
        line+=$(awk -v tr="$tread" -v t="$told" 'BEGIN { printf ", other %.3f s (%.2fx)", t, t / tr }')
    fi
    echo "$line, load $load0..$(cut -d' ' -f1 /proc/loadavg)"
done
if [[ -n $OTHER ]]; then
    same=yes
    if [[ $TOOL == partvtk ]]; then
        for f in "$OUT"/kept/*.vtk; do cmp -s "$f" "$OUT/out_other/$(basename "$f")" || same=no; done
    else
        for f in "$OUT"/out_this/*.csv; do cmp -s "$f" "$OUT/out_other/$(basename "$f")" || same=no; done
    fi
    echo "outputs the same bytes as the other binary's: $same"
fi
rm -rf "$OUT/kept"
rm -rf "$OUT/out_this" "$OUT/out_other"
