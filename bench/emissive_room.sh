#!/usr/bin/env bash
# Issue 25: the emissive room (bench/emissive_room.py) — an emissive-textured panel lighting a
# closed room, a normal-mapped back wall, a roughness-textured floor — rendered by svogi (both
# volumes, one and two bounces in the voxels) against Mitsuba references made from
# `svogi export --mitsuba` (max_depth 3 and 4, 1024 spp); camera 1 looks at the panel head-on
# for its emitted radiance. bench/emissive_room_metrics.py prints the figures of bench/README.md
# "Issue 25". Needs the release build and .venv (scripts/test.sh or scripts/bench.sh set it up).
# Usage: bash bench/emissive_room.sh [OUT]   (default out/emissive_room)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/emissive_room}"
mkdir -p "$out"
svogi=./build/release/tools/svogi
py=.venv/bin/python
"$py" bench/emissive_room.py "$out/scene" | tee "$out/scene.log"
scene="$out/scene/emissive_room.gltf"
for camera in 0 1; do
    "$svogi" export "$scene" --camera "$camera" --mitsuba "$out/mts$camera" --size 128x128 \
        > "$out/export$camera.log"
done
for depth in 3 4; do
    start=$SECONDS
    "$py" tools/reference.py render "$out/mts0" --spp 1024 --max-depth "$depth" \
        --out "$out/ref_depth$depth.exr" | tail -1
    echo "reference camera 0 max_depth $depth: $((SECONDS - start)) s"
done
"$py" tools/reference.py render "$out/mts1" --spp 256 --max-depth 2 --out "$out/ref_panel.exr" |
    tail -1
for volume in dense octree; do
    for bounces in 1 2; do
        name="${volume}_$bounces"
        "$svogi" render "$scene" --res 64 --size 128x128 --volume "$volume" --bounces "$bounces" \
            --out "$out/$name.exr" --report "$out/$name.json" > "$out/$name.log"
    done
    "$svogi" render "$scene" --camera 1 --res 64 --size 128x128 --volume "$volume" \
        --out "$out/panel_$volume.exr" > "$out/panel_$volume.log"
done
"$py" bench/emissive_room_metrics.py "$out"
