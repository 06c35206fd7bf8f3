#!/usr/bin/env bash
# Step 10 (issue 15), part 2: dynamic objects, partial update against full rebuild.
#  1. Time and memory per moved frame (svogi bench dynamic: the Cornell box's short block and
#     Sponza's vases along a path, 64^3 and 128^3, both volumes), into OUT/dynamic.md and .json,
#     and the plot OUT/dynamic.png.
#  2. Error: the Cornell box's short block moved by 0.1,0,0.05 (the path's end) at 64^3 and
#     128x128, gi: the last frame of a partial and of a full update, and a fresh render of the
#     moved scene, both volumes, against a Mitsuba reference of the moved scene (max_depth 3,
#     512 spp); bench/dynamic_metrics.py prints the table of bench/README.md "Step 10: dynamic
#     objects".
#  3. Motion (issue 26): the short block moved by 2 voxels in 16 steps of 1/8 voxel at 64^3,
#     128x128, mode indirect, both volumes, with the interleaved diffuse cones and without
#     (svogi bench dynamic --motion-only --save-images, into OUT/motion and
#     OUT/motion_shared_cones); bench/dynamic_metrics.py --motion recomputes the figures from
#     the saved frames and prints the motion table of bench/README.md.
# Needs the release build and .venv (scripts/test.sh or scripts/bench.sh set them up).
# Usage: bash bench/dynamic.sh [OUT] [BENCH_ARGS...]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/dynamic}"
shift || true
mkdir -p "$out"
svogi=./build/release/tools/svogi
# SKIP_TIMINGS=1 leaves out part 1, SKIP_MOTION=1 part 3.
if [ "${SKIP_TIMINGS:-0}" != 1 ]; then
    "$svogi" bench dynamic --no-motion --frames 4 --out "$out" "$@"
    .venv/bin/python bench/dynamic_plot.py "$out"
fi
move="0.1,0,0.05"
"$svogi" export cornell --dynamic short_block --dynamic-offset "$move" --mitsuba "$out/mts" \
    --size 128x128 > "$out/export.log"
.venv/bin/python tools/reference.py render "$out/mts" --spp 512 --max-depth 3 \
    --out "$out/ref3.exr" | tail -1
for volume in dense octree; do
    for update in partial full; do
        # Frame 1 builds with the block where it was loaded, frame 2 moves it to the path's end.
        "$svogi" render cornell --res 64 --size 128x128 --volume "$volume" \
            --dynamic short_block --path "0,0,0;$move" --frames 2 --dynamic-update "$update" \
            --out "$out/${volume}_${update}.exr" --report "$out/${volume}_${update}.json" \
            > /dev/null
    done
    # A fresh render of the moved scene: one frame with the block at the path's end.
    "$svogi" render cornell --res 64 --size 128x128 --volume "$volume" \
        --dynamic short_block --path "$move" --out "$out/${volume}_fresh.exr" \
        --report "$out/${volume}_fresh.json" > /dev/null
done
.venv/bin/python bench/dynamic_metrics.py "$out"
if [ "${SKIP_MOTION:-0}" != 1 ]; then
    "$svogi" bench dynamic --motion-only --save-images --out "$out/motion"
    "$svogi" bench dynamic --motion-only --save-images --no-interleaved-cones \
        --out "$out/motion_shared_cones"
    .venv/bin/python bench/dynamic_metrics.py --motion "$out/motion" "$out/motion_shared_cones"
fi
