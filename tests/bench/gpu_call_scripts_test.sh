#!/usr/bin/env bash
# bench/gpu_stage.sh packs what the bare device machine needs, and bench/gpu_call.sh refuses bad input by name and,
# short of time, skips every section by name instead of running past its limit. No GPU needed.
#   gpu_call_scripts_test.sh SOURCE_DIR BUILD_DIR
set -u
src=$1 build=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
[ -x "$build/tests/sphcore/sphcore_gpu_tests" ] || { echo "no CUDA build: nothing to pack"; exit 77; }
export COAST_DEVRUN=$tmp/devrun COAST_CALL_WORK=$tmp/work
"$src/bench/gpu_stage.sh" base "$build" -tools > "$tmp/stage.log" 2>&1 || fail "stage -tools: $(cat "$tmp/stage.log")"
"$src/bench/gpu_stage.sh" new "$build" > "$tmp/stage2.log" 2>&1 || fail "stage: $(cat "$tmp/stage2.log")"
list=$(tar tJf "$COAST_DEVRUN/base.tar.xz")
for f in base/bin/sphcore base/bin/sphcore_gpu_tests base/bin/gencase base/bin/partstats base/lib/libtinyxml2.so.9; do
  grep -qx "$f" <<< "$list" || fail "base.tar.xz lacks $f"
done
grep -q "libc.so" <<< "$list" && fail "base.tar.xz carries the C runtime"
tar tJf "$COAST_DEVRUN/new.tar.xz" | grep -q "^new/lib/" && fail "new.tar.xz has libraries without -tools"
"$src/bench/gpu_stage.sh" solo "$build" -solver > "$tmp/stage3.log" 2>&1 || fail "stage -solver: $(cat "$tmp/stage3.log")"
[ "$(tar tJf "$COAST_DEVRUN/solo.tar.xz" | grep -v '/$')" = "solo/bin/sphcore" ] || fail "-solver packed more than sphcore"
out=$("$src/bench/gpu_stage.sh" y "$build" -all 2>&1) && fail "an unknown option was taken"
grep -q "expected -tools, -solver" <<< "$out" || fail "unknown option: $out"
out=$("$src/bench/gpu_stage.sh" 'bad name' "$build" 2>&1) && fail "a bad NAME was taken"
grep -q "letters, digits" <<< "$out" || fail "bad NAME: $out"
out=$("$src/bench/gpu_stage.sh" x "$tmp/nobuild" 2>&1) && fail "a missing build was taken"
grep -q "not built" <<< "$out" || fail "missing build: $out"

cd "$src"
mkdir -p "$tmp/out"
out=$(OUT=$tmp/out TREES="base gone" bash bench/gpu_call.sh 2>&1) && fail "a missing tree was taken"
grep -q "gone.tar.xz missing" <<< "$out" || fail "missing tree: $out"
out=$(OUT=$tmp/out bash bench/gpu_call.sh 2>&1) && fail "no TREES was taken"
grep -q "TREES" <<< "$out" || fail "no TREES: $out"
OUT=$tmp/out TREES="base new" BUDGET=20 bash bench/gpu_call.sh > "$tmp/call.log" 2>&1 || fail "short call: $(tail "$tmp/call.log")"
for s in tests shapes forest 12.6M ncu 3.3M phases; do
  grep -q "^SKIP $s " "$tmp/out/summary.txt" || fail "no 'SKIP $s' in the summary: $(cat "$tmp/out/summary.txt")"
done
[ -f "$tmp/out/logs.tar.gz" ] || fail "no logs.tar.gz"
echo "gpu_call_scripts_test: passed"
