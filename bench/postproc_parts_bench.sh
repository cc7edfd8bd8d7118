#!/usr/bin/env bash
# measuretool (the bench's 5,000 points) or partvtk (legacy .vtk only) on 100 distinct parts of 2 M particles
# on disk (8.8 GB in OUTDIR/data, generated when missing), against reading them, each from a cold page cache
# (dropped before the read and before the tool: root only, else those rows are skipped) and from a warm one:
# the issue's case as it is after a run, when the Part files may or may not still be cached.
#
#   bench/postproc_parts_bench.sh measuretool|partvtk OUTDIR [ROUNDS] [OTHER_BINARY]
#
# Each round times the typed reader (coast_postproc_bench_data read), this build's tool and, when given,
# another binary of the same tool, cold then warm, so the figures of one round share the same minutes.
# partvtk writes 9 GB into OUTDIR per run (removed after it, and synced before the next step).
set -euo pipefail

source "$(dirname "$0")/postproc_bench_common.sh"
pb_args 2 "$@"
pb_data 100

canDrop=no
if [[ -w /proc/sys/vm/drop_caches ]]; then canDrop=yes; fi
drop() { sync; echo 3 > /proc/sys/vm/drop_caches; }
readTime() { local t0; t0=$(pb_now); "$GEN" read "$DATA" > /dev/null 2>&1; pb_secs "$t0" "$(pb_now)"; }
tool() { pb_tool "$1" "$2" "$DATA"; }
clean() { [[ $TOOL == partvtk ]] && rm -rf "$1"; return 0; }
what="measuretool, 5,000 points"
[[ $TOOL == partvtk ]] && what="partvtk, legacy .vtk only"
echo "$what, 100 distinct parts of $NP particles in $DATA ($(stat -f -c %T "$DATA"), $(du -sh "$DATA" | cut -f1)), $(nproc) cores"
[[ $canDrop == yes ]] || echo "(not root: the page cache cannot be dropped, cold rows skipped)"
for ((r = 1; r <= ROUNDS; r++)); do
    for state in cold warm; do
        [[ $state == cold && $canDrop == no ]] && continue
        if [[ $state == cold ]]; then drop; else "$GEN" read "$DATA" > /dev/null 2>&1; fi
        tread=$(readTime)
        [[ $state == cold ]] && drop
        tnew=$(tool "$THIS" "$OUT/out_this")
        clean "$OUT/out_this"
        line=$(awk -v r="$r" -v s="$state" -v tr="$tread" -v t="$tnew" 'BEGIN { printf "round %d, %s: read %.3f s, this build %.3f s (%.2fx)", r, s, tr, t, t / tr }')
        if [[ -n $OTHER ]]; then
            [[ $state == cold ]] && drop
            told=$(tool "$OTHER" "$OUT/out_other")
            clean "$OUT/out_other"
            line+=$(awk -v tr="$tread" -v t="$told" 'BEGIN { printf ", other %.3f s (%.2fx)", t, t / tr }')
        fi
        echo "$line, load $(cut -d' ' -f1 /proc/loadavg)"
    done
done
if [[ -n $OTHER && $TOOL == measuretool ]]; then
    same=yes
    for f in "$OUT"/out_this/*.csv; do cmp -s "$f" "$OUT/out_other/$(basename "$f")" || same=no; done
    echo "outputs the same bytes as the other binary's: $same"
fi
rm -rf "$OUT/out_this" "$OUT/out_other"
