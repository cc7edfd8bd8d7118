#!/usr/bin/env bash
# bench/postproc_links_bench.sh and bench/postproc_parts_bench.sh refuse a bad command line and a missing build by
# name, before generating any data (their real runs write gigabytes: they are benches, not tests).
#   postproc_bench_scripts_test.sh SOURCE_DIR
set -u
src=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
for s in postproc_links_bench.sh postproc_parts_bench.sh; do
  out=$("$src/bench/$s" 2>&1); rc=$?
  [ $rc -eq 2 ] && grep -q "usage:" <<< "$out" || fail "$s without arguments: rc $rc, $out"
  out=$("$src/bench/$s" isosurface "$tmp/o" 2>&1); rc=$?
  [ $rc -eq 2 ] || fail "$s took an unknown tool: rc $rc, $out"
  out=$(COAST_BUILD_DIR=$tmp/nobuild "$src/bench/$s" measuretool "$tmp/o" 2>&1); rc=$?
  [ $rc -eq 1 ] && grep -q "not built" <<< "$out" || fail "$s with no build: rc $rc, $out"
  [ -e "$tmp/o/data" ] && fail "$s made data before refusing"
done
echo "postproc_bench_scripts_test: passed"
