#!/usr/bin/env bash
# Packs a build's GPU binaries for the device machine, which starts bare and has neither our libraries nor a
# compiler cache: .devrun/NAME.tar.xz holds NAME/bin (sphcore, sphcore_gpu_tests; with -tools also gencase,
# partstats, dambreak_box, measuretool) and, with -tools, NAME/lib (the shared libraries they need beyond the C/C++ runtime);
# with -solver only NAME/bin/sphcore, for a tree that is timed but not tested (a call carries 64 MiB at most);
# with -study NAME/bin holds the coastal-forest study (coastal-forest, gencase, sphcore, runup, measuretool) and
# NAME/lib their libraries (VTK's among them); with -validate NAME/bin holds bench/validate's binary, NAME/lib its
# libraries and NAME/reference/experiments the measured data it compares with, and reference/gencase_examples the floating cylinder's
# case and curves (from ../shared; never committed).
# bench/gpu_call.sh unpacks and runs them. .devrun is ignored (.gitignore): name its files in the call's `carry`.
#   [COAST_DEVRUN=dir] bench/gpu_stage.sh NAME [BUILD_DIR] [-tools|-solver|-study|-validate]
set -euo pipefail
[[ $# -ge 1 ]] || { echo "usage: $0 NAME [BUILD_DIR] [-tools|-solver|-study|-validate]" >&2; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
name=$1 build=${2:-$root/build} tools=${3:-}
devrun=${COAST_DEVRUN:-$root/.devrun}
[[ $name =~ ^[A-Za-z0-9_-]+$ ]] || { echo "$0: NAME: letters, digits, '_' and '-' only, not '$name'" >&2; exit 2; }
[[ -z $tools || $tools == -tools || $tools == -solver || $tools == -study || $tools == -validate ]] ||
  { echo "$0: expected -tools, -solver, -study, -validate or nothing, not '$tools'" >&2; exit 2; }
needed=(sphcore/sphcore)
[[ $tools == -solver || $tools == -study || $tools == -validate ]] || needed+=(tests/sphcore/sphcore_gpu_tests)
[[ $tools != -study ]] || needed+=(gencase/gencase postproc/runup postproc/measuretool study/coastal_forest/coastal-forest)
[[ $tools != -validate ]] || needed+=(bench/validation/validate)
for b in "${needed[@]}"; do
  [[ -x $build/$b ]] || { echo "$0: $build/$b not built (a CUDA build with the tests)" >&2; exit 1; }
done
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
mkdir -p "$stage/$name/bin" "$devrun"
cp "$build/sphcore/sphcore" "$stage/$name/bin/"
[[ $tools == -solver || $tools == -study || $tools == -validate ]] || cp "$build/tests/sphcore/sphcore_gpu_tests" "$stage/$name/bin/"
if [[ $tools == -tools || $tools == -study || $tools == -validate ]]; then
  if [[ $tools == -tools ]]; then bins=("$build/gencase/gencase" "$build/tools/partstats" "$build/bench/dambreak_box" "$build/postproc/measuretool")
  elif [[ $tools == -validate ]]; then bins=("$build/bench/validation/validate")
    mkdir -p "$stage/$name/reference/gencase_examples" && cp -r "$root/../shared/reference/experiments" "$stage/$name/reference/"
    # The floating cylinder's case and its reference curves, as the real GenCase's corpus holds them.
    cp -r "$root/../shared/reference/gencase_examples/main_11_CaseFloatingSphereVal2D" "$stage/$name/reference/gencase_examples/"
  else bins=("$build/gencase/gencase" "$build/postproc/runup" "$build/postproc/measuretool" "$build/study/coastal_forest/coastal-forest"); fi
  cp "${bins[@]}" "$stage/$name/bin/"
  mkdir -p "$stage/$name/lib"
  # Every library the binaries load except the C/C++ runtime, which the device image has.
  ldd "${bins[@]}" "$build/sphcore/sphcore" | awk '$3 ~ /^\// {print $3}' | sort -u |
    grep -v -E '/(libc|libm|libstdc\+\+|libgcc_s|ld-linux[^/]*)\.so' | while read -r l; do cp -L "$l" "$stage/$name/lib/"; done
fi
# The dam break's definition, which the device needs and ../shared (not carried) holds; ignored, never committed.
def=$root/../shared/reference/dambreak_full/CaseDambreak_Def.xml
if [[ -f $def ]]; then mkdir -p "$devrun/def" && cp "$def" "$devrun/def/"; fi
tar cJf "$devrun/$name.tar.xz.tmp" -C "$stage" "$name"
mv "$devrun/$name.tar.xz.tmp" "$devrun/$name.tar.xz"
echo "$devrun/$name.tar.xz: $(du -h "$devrun/$name.tar.xz" | cut -f1) ($(git -C "$root" log --oneline -1 | cut -c1-60))"
