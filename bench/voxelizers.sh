#!/usr/bin/env bash
# Step 10 (issue 15), part 3: the rasterizer and the compute voxelizer side by side.
#  1. Time, voxels, fragments and memory per scene, resolution and mode (svogi bench
#     voxelizers: cornell, cornell_bunny and sponza at 64^3 to 256^3), into
#     OUT/voxelizers.md.
#  2. Error: the Cornell box at 64^3 and 128x128, gi, both volumes, each mode with each
#     voxelizer, against a Mitsuba reference of max_depth 3 (512 spp); then
#     bench/voxelizer_metrics.py prints the table of bench/README.md "Step 10: the compute
#     voxelizer".
# Needs the release build and .venv (scripts/test.sh or scripts/bench.sh set them up).
# Usage: bash bench/voxelizers.sh [OUT] [BENCH_ARGS...]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/voxelizers}"
shift || true
mkdir -p "$out"
svogi=./build/release/tools/svogi
# SKIP_TIMINGS=1 runs only part 2.
if [ "${SKIP_TIMINGS:-0}" != 1 ]; then
    "$svogi" bench voxelizers --repeats 4 --out "$out" "$@"
    .venv/bin/python bench/voxelizer_plot.py "$out"
fi
"$svogi" export cornell --mitsuba "$out/mts" --size 128x128 > "$out/export.log"
.venv/bin/python tools/reference.py render "$out/mts" --spp 512 --max-depth 3 \
    --out "$out/ref3.exr" | tail -1
for volume in dense octree; do
    for mode in thin conservative; do
        for voxelizer in raster compute; do
            name="${volume}_${mode}_${voxelizer}"
            "$svogi" render cornell --res 64 --size 128x128 --volume "$volume" \
                --voxelize "$mode" --voxelizer "$voxelizer" --out "$out/$name.exr" \
                --report "$out/$name.json" > "$out/$name.log"
        done
    done
done
.venv/bin/python bench/voxelizer_metrics.py "$out"
