#!/usr/bin/env bash
# Step 10 (issue 15), part 1: the Cornell box at 64^3 and 128x128 with one and two bounces in
# the voxels, both volumes, against Mitsuba references of max_depth 2, 3 and 4 (512 spp); then
# bench/bounce_metrics.py prints the figures of bench/README.md "Step 10". Needs the release
# build and .venv (scripts/test.sh or scripts/bench.sh set it up). Usage: bash bench/bounces.sh [OUT]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/bounces}"
mkdir -p "$out"
svogi=./build/release/tools/svogi
"$svogi" export cornell --mitsuba "$out/mts" --size 128x128 > "$out/export.log"
for depth in 2 3 4; do
    start=$SECONDS
    .venv/bin/python tools/reference.py render "$out/mts" --spp 512 --max-depth "$depth" \
        --out "$out/ref$depth.exr" | tail -1
    echo "reference max_depth $depth: $((SECONDS - start)) s"
done
for volume in dense octree; do
    for bounces in 1 2; do
        for mode in gi indirect; do
            "$svogi" render cornell --res 64 --size 128x128 --volume "$volume" --bounces "$bounces" \
                --mode "$mode" --out "$out/${mode}_${volume}_$bounces.exr" \
                --report "$out/${mode}_${volume}_$bounces.json" > "$out/${mode}_${volume}_$bounces.log"
        done
    done
done
.venv/bin/python bench/bounce_metrics.py "$out"
