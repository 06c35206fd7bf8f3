#!/usr/bin/env bash
# Reproduces bench/README.md's tables and plots: installs what is missing (the packages of
# setup.sh, python3-venv and matplotlib in .venv), builds the release preset, runs svogi bench
# and draws the plots. Extra arguments go to svogi bench (e.g. --gpu, --cell 3, --repeats 5).
#   bash scripts/bench.sh                       # default matrix -> bench/results/llvmpipe
#   SVOGI_BENCH_OUT=DIR bash scripts/bench.sh --gpu
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
svogi_install_python_tools
cd "$svogi_root"
cmake --preset release
cmake --build --preset release
out=${SVOGI_BENCH_OUT:-bench/results/llvmpipe}
./build/release/tools/svogi bench --out "$out" "$@"
./build/release/tools/svogi bench --summarize --out "$out"
.venv/bin/python tools/bench_plots.py "$out"
