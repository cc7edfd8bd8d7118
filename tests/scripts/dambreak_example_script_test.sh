#!/usr/bin/env bash
# DualSPHysics's dam-break example script (examples/main/01_DamBreak/xCaseDambreak_linux64_CPU.sh) with our
# binaries in place of GenCase_linux64, DualSPHysics5.4CPU_linux64, PartVTK_linux64, ...: its command lines in its
# order with its options verbatim, on the reference coarse dam break (TimeMax 0.3 s in its definition). Every file
# the real tools write for those lines must exist and be non-empty, and match the real tools' outputs in
# ../shared/reference where those exist. The post-processing lines run twice: on our solver's data, and (the
# script's option 2, post-processing only) on a folder whose data/ is the real solver's, where PartVTK's and
# MeasureTool's outputs must be byte-identical to theirs. A failing line is reported and the next ones still run,
# so one run names every gap. Skipped (77) without the reference.
#   dambreak_example_script_test.sh SOURCE_DIR BUILD_DIR SHARED_DIR
set -u
src=$1 build=$2 shared=$3
ref=$shared/reference/dambreak_coarse
ex=$shared/reference/gencase_examples/main_01_CaseDambreak
if [ ! -d "$ref/data" ] || [ ! -f "$ex/CaseDambreak_FileBoxes.txt" ]; then echo "no reference data: skipped"; exit 77; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
# What the flow still lacks, each with a piece of the failure message it gives. A known gap is reported, not
# failed; one that no longer occurs fails the test until it is taken off this list (as the gencase corpus does).
known_gaps=(
)
declare -A gap_seen
fail() {
  local g
  for g in "${known_gaps[@]}"; do
    if [[ "$*" == *"$g"* ]]; then echo "known gap: $*" >&2; gap_seen[$g]=1; return; fi
  done
  echo "FAIL: $*" >&2; failures=$((failures + 1))
}

# The example folder: the definition and the files the script names (read in place, never copied into the repo).
cd "$work"
ln -s "$ref/CaseDambreakCoarse_Def.xml" .
for f in CaseDambreak_PointsVelocity.txt CaseDambreak_PointsPressure_Incorrect.txt \
         CaseDambreak_PointsPressure_Correct.txt CaseDambreak_FileBoxes.txt; do ln -s "$ex/$f" .; done

# "executables" are ours.
gencase=$build/gencase/gencase
dualsphysicscpu=$build/sphcore/sphcore
partvtk=$build/postproc/partvtk
partvtkout=$build/postproc/partvtkout
measuretool=$build/postproc/measuretool
computeforces=$build/postproc/computeforces
isosurface=$build/postproc/isosurface
flowtool=$build/postproc/flowtool
partstats=$build/tools/partstats
for b in "$gencase" "$dualsphysicscpu" "$partvtk" "$partvtkout" "$measuretool" "$computeforces" "$isosurface" \
         "$flowtool" "$partstats"; do
  [ -x "$b" ] || { echo "FAIL: $b is not built" >&2; exit 1; }
done
step() {  # runs one line of the script; a failure is counted and the flow goes on
  local what=$1; shift
  "$@" > "$work/step.log" 2>&1 || fail "$what: exit $? ($(tail -n 1 "$work/step.log"))"
}
name=CaseDambreakCoarse
dirout=${name}_out
diroutdata=${dirout}/data

# Executes GenCase to create initial files for simulation.
step GenCase ${gencase} ${name}_Def ${dirout}/${name} -save:all
# Executes DualSPHysics to simulate SPH method.
step DualSPHysics ${dualsphysicscpu} ${dirout}/${name} ${dirout} -dirdataout data -svres

postprocessing() {  # the script's post-processing lines, verbatim
  local dirout=$1 diroutdata=$1/data dirout2
  dirout2=${dirout}/particles
  step PartVTK ${partvtk} -dirin ${diroutdata} -savevtk ${dirout2}/PartFluid -onlytype:-all,+fluid
  step PartVTKOut ${partvtkout} -dirin ${diroutdata} -savevtk ${dirout2}/PartFluidOut -SaveResume ${dirout2}/_ResumeFluidOut
  dirout2=${dirout}/measuretool
  step MeasureTool:velocity ${measuretool} -dirin ${diroutdata} -points CaseDambreak_PointsVelocity.txt -onlytype:-all,+fluid -vars:-all,+vel.x,+vel.m -savevtk ${dirout2}/PointsVelocity -savecsv ${dirout2}/_PointsVelocity
  step MeasureTool:pressure_incorrect ${measuretool} -dirin ${diroutdata} -points CaseDambreak_PointsPressure_Incorrect.txt -onlytype:-all,+fluid -vars:-all,+press,+kcorr -kcusedummy:0 -kclimit:0.5 -savevtk ${dirout2}/PointsPressure_Incorrect -savecsv ${dirout2}/_PointsPressure_Incorrect
  step MeasureTool:pressure_correct ${measuretool} -dirin ${diroutdata} -points CaseDambreak_PointsPressure_Correct.txt -onlytype:-all,+fluid -vars:-all,+press,+kcorr -kcusedummy:0 -kclimit:0.5 -savevtk ${dirout2}/PointsPressure_Correct -savecsv ${dirout2}/_PointsPressure_Correct
  dirout2=${dirout}/forces
  step ComputeForces ${computeforces} -dirin ${diroutdata} -onlymk:20 -viscoart:0.1 -savecsv ${dirout2}/_ForceBuilding
  dirout2=${dirout}/surface
  local planesy="-slicevec:0:0.1:0:0:1:0 -slicevec:0:0.2:0:0:1:0 -slicevec:0:0.3:0:0:1:0 -slicevec:0:0.4:0:0:1:0 -slicevec:0:0.5:0:0:1:0 -slicevec:0:0.6:0:0:1:0"
  local planesx="-slicevec:0.1:0:0:1:0:0 -slicevec:0.2:0:0:1:0:0 -slicevec:0.3:0:0:1:0:0 -slicevec:0.4:0:0:1:0:0 -slicevec:0.5:0:0:1:0:0 -slicevec:0.6:0:0:1:0:0 -slicevec:0.7:0:0:1:0:0 -slicevec:0.8:0:0:1:0:0 -slicevec:0.9:0:0:1:0:0 -slicevec:1.0:0:0:1:0:0"
  local planesd="-slice3pt:0:0:0:1:0.7:0:1:0.7:1"
  step IsoSurface ${isosurface} -dirin ${diroutdata} -saveiso ${dirout2}/Surface -vars:-all,vel,rhop,idp,type -saveslice ${dirout2}/Slices ${planesy} ${planesx} ${planesd}
  dirout2=${dirout}/flow
  step FlowTool ${flowtool} -dirin ${diroutdata} -fileboxes CaseDambreak_FileBoxes.txt -savecsv ${dirout2}/_ResultFlow.csv -savevtk ${dirout2}/Boxes.vtk
}
postprocessing ${dirout}
# Option 2 of the script on the real solver's Part files.
refout=${name}_refdata_out
mkdir ${refout} && ln -s "$ref/data" ${refout}/data
postprocessing ${refout}

# Every file the real tools write for these lines (GenCase's and the solver's as in the reference folder; the
# post-processing tools' by their naming: one file per part, NNNN = 0000..0003) exists and is not empty.
parts="0000 0001 0002 0003"
expected="$name.xml $name.bi4 $name.out ${name}_All.vtk ${name}_Bound.vtk ${name}_Fluid.vtk ${name}_MkCells.vtk
  ${name}_Box_Dp.vtk ${name}_Building_Dp.vtk Run.out Run.csv RunPARTs.csv data/PartInfo.ibi4 data/Part_Head.ibi4
  data/PartOut_000.obi4"
for p in $parts; do expected="$expected data/Part_$p.bi4"; done
post="particles/_ResumeFluidOut.csv measuretool/_PointsVelocity_Vel.x.csv measuretool/_PointsVelocity_Vel.m.csv
  measuretool/_PointsPressure_Incorrect_Press.csv measuretool/_PointsPressure_Incorrect_Kcorr.csv
  measuretool/_PointsPressure_Correct_Press.csv measuretool/_PointsPressure_Correct_Kcorr.csv
  forces/_ForceBuilding.csv flow/_ResultFlow.csv"
for p in $parts; do
  post="$post particles/PartFluid_$p.vtk measuretool/PointsVelocity_$p.vtk measuretool/PointsPressure_Incorrect_$p.vtk
    measuretool/PointsPressure_Correct_$p.vtk surface/Surface_$p.vtk surface/Slices_$p.vtk flow/Boxes_$p.vtk"
done
for f in $expected $post; do [ -s "$dirout/$f" ] || fail "missing or empty: $dirout/$f"; done
for f in $post; do [ -s "$refout/$f" ] || fail "missing or empty: $refout/$f"; done

same_bytes() { cmp -s "$1" "$2" || fail "$1 differs from the real tool's $2"; }
# GenCase: the particle and shape VTK files byte for byte; Case.xml line for line but its line 2 (app, date);
# Case.bi4 the same items and values (bi4info's listing: counts, constants, array ranges) but its AppName.
for s in _All.vtk _Bound.vtk _Fluid.vtk _Box_Dp.vtk _Building_Dp.vtk; do same_bytes "$dirout/$name$s" "$ref/$name$s"; done
# _MkCells.vtk: the same quads, Mk and Type in the same order (gencase.ReferenceDambreakVtk.MkCellsAsGenCase), but
# 18 of the 50 quads list their corners in another order: the same size and the same POLYGONS header here.
if [ -f "$dirout/${name}_MkCells.vtk" ]; then
  [ "$(stat -c %s "$dirout/${name}_MkCells.vtk")" = "$(stat -c %s "$ref/${name}_MkCells.vtk")" ] ||
    fail "${name}_MkCells.vtk: not the size of the real tool's"
  [ "$(grep -a '^POLYGONS' "$dirout/${name}_MkCells.vtk")" = "$(grep -a '^POLYGONS' "$ref/${name}_MkCells.vtk")" ] ||
    fail "${name}_MkCells.vtk: not the real tool's polygon count"
fi
diff -q <(sed 2d "$dirout/$name.xml") <(sed 2d "$ref/$name.xml") > /dev/null || fail "$name.xml differs from GenCase's"
listing() { "$build/tools/bi4info" "$1" | tail -n +2 | grep -v 'AppName:'; }
[ -x "$build/tools/bi4info" ] && { diff -q <(listing "$dirout/$name.bi4") <(listing "$ref/$name.bi4") > /dev/null ||
  fail "$name.bi4 differs from GenCase's (bi4info)"; }
# The solver: the same part times (within 1 ms), fluid count, front (0.5 %) and kinetic energy (2 %) as the real
# DualSPHysics run (they agree to 0.1 % and 0.7 %, README).
for p in $parts; do
  f=$diroutdata/Part_$p.bi4
  [ -f "$f" ] || continue
  read -r ours theirs < <("$partstats" -mass:0.008 "$f" "$ref/data/Part_$p.bi4" | tail -n 2 | paste -s -d ' ')
  awk -v a="$ours" -v b="$theirs" -v p="$p" 'BEGIN { split(a, o, ";"); split(b, t, ";");
    bad = (o[2] - t[2] > 1e-3 || t[2] - o[2] > 1e-3) || o[3] != t[3] ||
          (o[4] - t[4]) ^ 2 > (0.005 * t[4]) ^ 2 || (o[6] - t[6]) ^ 2 > (0.02 * t[6] + 1e-9) ^ 2;
    if (bad) { print "part " p ": ours " a " against " b; exit 1 } }' || fail "solver part $p is off the real run"
done
# Run.csv: DualSPHysics's columns first, as its header names them.
refhead=$(head -n 1 "$ref/Run.csv" | tr -d '\r' | cut -d ';' -f 1-26)
[ "$(head -n 1 "$dirout/Run.csv" | tr -d '\r' | cut -d ';' -f 1-26)" = "$refhead" ] || fail "Run.csv's columns differ"
# RunPARTs.csv: DualSPHysics's header verbatim, a row per part, the steps of each part within 5 % of the real run's.
[ "$(head -n 1 "$dirout/RunPARTs.csv" | tr -d '\r')" = "$(head -n 1 "$ref/RunPARTs.csv" | tr -d '\r')" ] ||
  fail "RunPARTs.csv's header differs from DualSPHysics's"
rows() { grep -E '^[0-9]' "$1" | tr -d '\r' | cut -d ';' -f 1,3; }  # the data rows (a legend of the columns follows)
[ "$(rows "$dirout/RunPARTs.csv" | wc -l)" = "$(rows "$ref/RunPARTs.csv" | wc -l)" ] || fail "RunPARTs.csv: not one row per part"
grep -q '^# NpOutRho: ' "$dirout/RunPARTs.csv" || fail "RunPARTs.csv: no legend of its columns"
paste -d ';' <(rows "$dirout/RunPARTs.csv") <(rows "$ref/RunPARTs.csv") |
  awk -F';' '$1 != $3 || ($2 - $4) ^ 2 > (0.05 * $4) ^ 2 { bad = 1 } END { exit bad }' ||
  fail "RunPARTs.csv: part numbers or steps per part off the real run's"
# PartVTK and MeasureTool on the real solver's data: the real tools' files byte for byte.
same_bytes "$refout/particles/PartFluid_0003.vtk" "$ref/particles/PartFluid_0003.vtk"
for v in Vel.x Vel.m; do
  same_bytes "$refout/measuretool/_PointsVelocity_$v.csv" "$ref/measuretool/_PointsVelocity_$v.csv"
  # On our solver's data: the same layout (the points' rows, the header, one row per part).
  [ "$(wc -l < "$dirout/measuretool/_PointsVelocity_$v.csv" 2>/dev/null)" = \
    "$(wc -l < "$ref/measuretool/_PointsVelocity_$v.csv")" ] || fail "our run's _PointsVelocity_$v.csv layout"
done

for g in "${known_gaps[@]}"; do
  [ -n "${gap_seen[$g]:-}" ] || { echo "FAIL: the known gap '$g' no longer occurs: take it off known_gaps" >&2; failures=$((failures + 1)); }
done
if [ $failures -ne 0 ]; then echo "dambreak_example_script_test: $failures failure(s)" >&2; exit 1; fi
echo "dambreak_example_script_test: passed, with ${#known_gaps[@]} known gaps"
