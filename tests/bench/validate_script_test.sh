#!/usr/bin/env bash
# bench/validate refuses a bad command line with exit status 2 and the word it did not know, before any run, and
# names a missing build.   validate_script_test.sh SOURCE_DIR BUILD_DIR
set -u
src=$1 build=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
expect() {  # expect RC TEXT ARGS...: the exit status and a part of the message
  local rc=$1 text=$2; shift 2
  local out got
  out=$(BUILD_DIR=$build bash "$src/bench/validate" "$@" 2>&1); got=$?
  [[ $got == "$rc" ]] || fail "validate $*: exit $got, expected $rc ($out)"
  [[ $out == *"$text"* ]] || fail "validate $*: no '$text' in: $out"
}
expect 2 "unknown option '--quik'" --quik
expect 2 "unexpected argument 'extra'" --quick extra
expect 2 "--only: expected still, dam, solitary, runup, floating or none, not 'waves'" --quick --only=still,waves
expect 2 "--dp: expected spacings in metres, not 'abc'" --dp=0.02,abc
expect 2 "--boundary: expected dbc or mdbc, not 'x'" --boundary=x
expect 1 "cannot read /nonexistent/runs.tsv" --only=none --with=/nonexistent/runs.tsv
expect 2 "--only needs a value" --only=
expect 0 "validate [--quick]" --help
# --with reports runs kept by --save: a line written here by hand (case, variant, dp, particles, steps, simulated
# time, wall time, backend, stable, stop reason, errors, description) comes out as the report's row.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf 'dam break 2-D\tDBC\t0.05\t1206\t4782\t0.76\t9.75\tGPU (a card)\t1\t\tfront RMS=2.553|front max=4.705\tthe case\n' > "$tmp/runs.tsv"
expect 0 "0 runs in" --only=none --with="$tmp/runs.tsv" --work="$tmp/w" --doc="$tmp/v.md"
grep -q '^| DBC | 0.05 | 1206 | 4782 | 9.8 | 5.91e+05 | GPU (a card) | +2.55 | +4.71 |$' "$tmp/v.md" || fail "--with: no row for the kept run in: $(cat "$tmp/v.md")"
printf 'dam break 2-D\tDBC\t0.05\n' > "$tmp/bad.tsv"
expect 1 "bad.tsv:1: expected 12 tab-separated fields, found 3" --only=none --with="$tmp/bad.tsv" --work="$tmp/w" --doc="$tmp/v.md"
out=$(BUILD_DIR=/nonexistent bash "$src/bench/validate" --quick 2>&1); rc=$?
[[ $rc == 2 && $out == *"/nonexistent/bench/validation/validate not built"* ]] || fail "missing build: exit $rc ($out)"
echo "bench/validate command line: ok"
