#!/usr/bin/env bash
# Packs a build's GPU binaries for the device machine, which starts bare and has neither our libraries nor a
# compiler cache: .devrun/NAME.tar.xz holds NAME/bin (sphcore, sphcore_gpu_tests; with -tools also gencase,
# partstats, dambreak_box) and, with -tools, NAME/lib (the shared libraries they need beyond the C/C++ runtime).
# bench/gpu_call.sh unpacks and runs them. .devrun is ignored (.gitignore): name its files in the call's `carry`.
#   bench/gpu_stage.sh NAME [BUILD_DIR] [-tools]
set -euo pipefail
[[ $# -ge 1 ]] || { echo "usage: $0 NAME [BUILD_DIR] [-tools]" >&2; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
name=$1 build=${2:-$root/build} tools=${3:-}
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
mkdir -p "$stage/$name/bin" "$root/.devrun"
cp "$build/sphcore/sphcore" "$build/tests/sphcore/sphcore_gpu_tests" "$stage/$name/bin/"
if [[ $tools == -tools ]]; then
  bins=("$build/gencase/gencase" "$build/tools/partstats" "$build/bench/dambreak_box")
  cp "${bins[@]}" "$stage/$name/bin/"
  mkdir -p "$stage/$name/lib"
  # Every library the binaries load except the C/C++ runtime, which the device image has.
  ldd "${bins[@]}" "$build/sphcore/sphcore" | awk '$3 ~ /^\// {print $3}' | sort -u |
    grep -v -E '/(libc|libm|libstdc\+\+|libgcc_s|ld-linux[^/]*)\.so' | while read -r l; do cp -L "$l" "$stage/$name/lib/"; done
fi
# The dam break's definition, which the device needs and ../shared (not carried) holds; ignored, never committed.
def=$root/../shared/reference/dambreak_full/CaseDambreak_Def.xml
if [[ -f $def ]]; then mkdir -p "$root/.devrun/def" && cp "$def" "$root/.devrun/def/"; fi
tar cJf "$root/.devrun/$name.tar.xz.tmp" -C "$stage" "$name"
mv "$root/.devrun/$name.tar.xz.tmp" "$root/.devrun/$name.tar.xz"
echo "$root/.devrun/$name.tar.xz: $(du -h "$root/.devrun/$name.tar.xz" | cut -f1) ($(git -C "$root" log --oneline -1 | cut -c1-60))"
