#!/usr/bin/env bash
# One device call for the regular-wave piston: the CPU-GPU agreement tests of a piston flume (with and without
# AWAS), then DualSPHysics's own piston flumes on the GPU: main_10 for 5 s (DBC, what the real solver ran in
# ../shared/reference/solver_examples), main_10 for TLONG seconds with its AWAS (from 6 s) and without it (the
# <awas_zsurf> block taken out), and mdbc_06 (mDBC, a 1:10 beach, its TimeMax of 20 s); the water elevation at
# gauges every 1 m by our measuretool. The cases travel in CASEDIR (their Case.xml and Case.bi4.xz as the real
# GenCase wrote them), the pack is bench/gpu_stage.sh's -tools pack. Results land in OUTDIR (the device tool's
# $OUT): results.tar.xz (logs, paddle and AWAS files, <run>_Elevation.csv) and main_10's every tenth Part.
# Stage "float" runs others_MotionFloating (two sinking bodies) for 0.2 s and keeps its PartFloatInfo.ibi4, to
# compare with the real solver's (CASEDIR must then hold that case too).
# Stage "flap" runs main_08_CaseFlapBeach_REG (a flap, 0.66 m of water, a 1:10 beach from x = 9 m) taken at first
# order without its motion file (sphcore's flap makes first-order waves only) for 15 s, with gauges every 1 m
# over x = 1-8 m; stage "damp" runs main_10 without AWAS for TDAMP seconds with and without a damping zone
# (x = 6.5-8.5 m, redumax 10, to the wall at 9 m) under COAST_GPU_PHASES=1: the zone's cost per step and the
# reflection it takes away; stage "irr" runs main_09_CasePistonDamping_IRREG (JONSWAP Hs 0.15 m, Tp 2 s, 1024
# waves, its damping zone at x = 11-15.5 m) taken at first order with the random split and without its motion and
# series files, for its TimeMax of 30 s, with gauges every 1 m over x = 1-10 m.
# STAGES picks the parts (default "tests m10 awas m06"); TESTS the GPU tests' filter.
#   [TLONG=30] [TDAMP=10] [STAGES="..."] [TESTS=filter] bench/gpu_waves.sh PACK.tar.xz CASEDIR OUTDIR
set -uo pipefail
[[ $# -eq 3 ]] || { echo "usage: $0 PACK.tar.xz CASEDIR OUTDIR" >&2; exit 2; }
pack=$1 cases=$2 out=$3 tlong=${TLONG:-30} tdamp=${TDAMP:-10} stages=" ${STAGES:-tests m10 awas m06} "
on() { [[ $stages == *" $1 "* ]]; }
name=$(basename "$pack" .tar.xz)
mkdir -p /tmp/m "$out" && tar xJf "$pack" -C /tmp/m || exit 1
bin=/tmp/m/$name/bin
export LD_LIBRARY_PATH=/tmp/m/$name/lib
work=/tmp/waves
rm -rf "$work" && mkdir -p "$work"
m10=main_10_CasePistonWallAWAS_REG m06=mdbc_06_CaseWaveTank
for c in $m10 $m06; do
  cp "$cases/$c.xml" "$work/" && xz -dc "$cases/$c.bi4.xz" > "$work/$c.bi4" || exit 1
done
res=$work/res
mkdir -p "$res"
nvidia-smi --query-gpu=name --format=csv,noheader | tee "$res/card.txt"
if on tests; then
  "$bin/sphcore_gpu_tests" --gtest_filter="${TESTS:-GpuAgreement.PistonWaveFlume*}" > "$res/gpu_test.log" 2>&1
  grep -E "OK|FAILED|at t=" "$res/gpu_test.log"
fi
gauges() {  # gauges every metre along the flume, each a column of points through the still water level
  "$bin/measuretool" -dirdata "$work/$1/data" "-pointsdef:ptls[x=1:1:$2,y=0:0:1,z=0.3:0.005:141]" -vars:-all \
    -elevation -savecsv "$res/$1" -quiet
}
keep() { mkdir -p "$res/$1" && cp "$work/$1/"*.csv "$work/$1/Run.out" "$res/$1/"; }
if on m10; then
  "$bin/sphcore" -gpu "$work/$m10" "$work/m10" -tmax:5 -svres > "$res/m10.log" 2>&1
  tail -3 "$res/m10.log"
  gauges m10 8
  keep m10
  tar cJf "$out/m10_parts.tar.xz" -C "$work/m10/data" $(cd "$work/m10/data" && ls Part_00[0-9]0.bi4 Part_0100.bi4 Part_Head.ibi4)
fi
sed '/<awas_zsurf>/,/<\/awas_zsurf>/d' "$work/$m10.xml" > "$work/noawas.xml" && cp "$work/$m10.bi4" "$work/noawas.bi4"
on awas && for r in awas noawas; do
  c=$m10; [[ $r == noawas ]] && c=noawas
  "$bin/sphcore" -gpu "$work/$c" "$work/$r" -tmax:$tlong -tout:0.1 -svres > "$res/$r.log" 2>&1
  tail -3 "$res/$r.log"
  gauges $r 8
  keep $r
done
if on m06; then
  "$bin/sphcore" -gpu "$work/$m06" "$work/m06" -svres > "$res/m06.log" 2>&1
  tail -3 "$res/m06.log"
  gauges m06 6
  keep m06
fi
if on flap; then
  m08=main_08_CaseFlapBeach_REG
  sed -e 's/<waveorder value="2"/<waveorder value="1"/' -e 's/<savemotion /<_savemotion /' "$cases/$m08.xml" > "$work/flap.xml" &&
    xz -dc "$cases/$m08.bi4.xz" > "$work/flap.bi4" || exit 1
  "$bin/sphcore" -gpu "$work/flap" "$work/flap_run" -tmax:15 -tout:0.05 -svres > "$res/flap.log" 2>&1
  tail -3 "$res/flap.log"
  "$bin/measuretool" -dirdata "$work/flap_run/data" "-pointsdef:ptls[x=1:1:8,y=0:0:1,z=0.4:0.005:121]" -vars:-all \
    -elevation -savecsv "$res/flap" -quiet
  keep flap_run
fi
if on irr; then
  m09=main_09_CasePistonDamping_IRREG
  sed -e 's/<waveorder value="2"/<waveorder value="1"/' -e 's/value="stretched"/value="random"/' \
    -e 's/<savemotion /<_savemotion /' -e 's/<saveserie /<_saveserie /' "$cases/$m09.xml" > "$work/irr.xml" &&
    xz -dc "$cases/$m09.bi4.xz" > "$work/irr.bi4" || exit 1
  "$bin/sphcore" -gpu "$work/irr" "$work/irr_run" -tout:0.05 -svres > "$res/irr.log" 2>&1
  tail -3 "$res/irr.log"
  "$bin/measuretool" -dirdata "$work/irr_run/data" "-pointsdef:ptls[x=1:1:10,y=0:0:1,z=0.3:0.005:141]" -vars:-all \
    -elevation -savecsv "$res/irr" -quiet
  keep irr_run
fi
if on damp; then
  zone='<damping><dampingzone><limitmin x="6.5" y="0" z="0"/><limitmax x="8.5" y="0" z="0"/><overlimit value="1"/><redumax value="10"/></dampingzone></damping>'
  sed "s|</wavepaddles>|</wavepaddles>$zone|" "$work/noawas.xml" > "$work/damped.xml" && cp "$work/noawas.bi4" "$work/damped.bi4"
  for r in noawas damped; do
    COAST_GPU_PHASES=1 "$bin/sphcore" -gpu "$work/$r" "$work/d_$r" -tmax:$tdamp -tout:0.1 -svres > "$res/d_$r.log" 2>&1
    tail -3 "$res/d_$r.log"
    gauges d_$r 8
    keep d_$r
  done
fi
if on float; then
  ft=others_MotionFloating_CaseMotionFloating
  cp "$cases/$ft.xml" "$work/" && xz -dc "$cases/$ft.bi4.xz" > "$work/$ft.bi4" || exit 1
  "$bin/sphcore" -gpu "$work/$ft" "$work/float" -tmax:0.2 -svres > "$res/float.log" 2>&1
  tail -3 "$res/float.log"
  mkdir -p "$res/float" && cp "$work/float/data/PartFloatInfo.ibi4" "$work/float/FloatingMotion.csv" "$work/float/Run.out" "$res/float/"
fi
tar cf "$out/waves.tar" -C "$res" .
ls -la "$out" "$res"
