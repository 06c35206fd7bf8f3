#!/usr/bin/env bash
# Reproduces bench/README.md's tables and plots: installs what is missing (the packages of
# setup.sh, the Python tools' .venv), builds the release preset, runs svogi bench (saving each
# cell's images and each scene for Mitsuba), draws the plots, then path-traces each scene's
# reference (cached in out/references) and writes the error against run time. Extra arguments
# go to svogi bench (e.g. --gpu, --cell 3, --repeats 5); SVOGI_REFERENCE_SPP overrides the
# reference sample counts ("cornell=4096 sponza=256"); SVOGI_SKIP_REFERENCE=1 leaves the
# reference and the error out (on a GPU machine, whose CPUs would path-trace 1920x1080).
#   bash scripts/bench.sh                       # default matrix -> bench/results/llvmpipe
#   SVOGI_BENCH_OUT=DIR bash scripts/bench.sh --gpu
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
svogi_install_python_tools
cd "$svogi_root"
cmake --preset release
cmake --build --preset release
out=${SVOGI_BENCH_OUT:-bench/results/llvmpipe}
./build/release/tools/svogi bench matrix --save-images --out "$out" "$@"
./build/release/tools/svogi bench summarize --out "$out"
.venv/bin/python tools/bench_plots.py "$out"
[ "${SVOGI_SKIP_REFERENCE:-0}" = 1 ] && exit 0
spp=()
for s in ${SVOGI_REFERENCE_SPP:-cornell=4096 cornell_bunny=4096 sponza=1024}; do spp+=(--spp "$s"); done
.venv/bin/python tools/error_vs_time.py "$out" "${spp[@]}"
