#!/usr/bin/env bash
# Interleaved A/B of a shader change: one svogi binary, run after run with the shaders of commit
# BASE (git archive, through SVOGI_SHADER_DIR) and with the working tree's, so that both sides
# share the machine's state (a busy or throttled machine moves both alike). Each run is one
# `svogi bench matrix` of the given options (one cell); prints per run the median of each
# named stage and of the relight, then the ratio of the medians of the runs (new / old).
#
#   bash bench/shader_ab.sh BASE RUNS STAGE[,STAGE...] -- MATRIX-OPTIONS
#   bash bench/shader_ab.sh HEAD 3 octree_filter -- --scenes sponza --res 512 --volumes octree \
#       --filtering anisotropic --no-variations --repeats 5
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -ge 4 ] && [ "$4" = "--" ] || { echo "usage: $0 BASE RUNS STAGES -- MATRIX-OPTIONS" >&2; exit 2; }
base="$1" runs="$2" stages="$3"
shift 4
svogi="$root/build/release/tools/svogi"
[ -x "$svogi" ] || { echo "shader_ab: $svogi is not built" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/old"
git -C "$root" archive "$base" shaders | tar -x -C "$work/old"
for ((i = 1; i <= runs; ++i)); do
    for side in old new; do
        dir="$work/old/shaders"
        [ "$side" = new ] && dir="$root/shaders"
        SVOGI_SHADER_DIR="$dir" "$svogi" bench matrix "$@" --out "$work/$side.$i" > /dev/null
    done
done
python3 - "$work" "$runs" "$stages" <<'PY'
import json, statistics, sys
from pathlib import Path
work, runs, stages = Path(sys.argv[1]), int(sys.argv[2]), sys.argv[3].split(",")
medians = {}
for side in ("old", "new"):
    for i in range(1, runs + 1):
        cells = sorted((work / f"{side}.{i}").glob("cell_*.json"))
        if len(cells) != 1:
            sys.exit(f"shader_ab: the options give {len(cells)} cells, not one")
        r = json.loads(cells[0].read_text())
        row = {s: r["stages"][s]["wall_ms"]["median"] for s in stages}
        row["relight"] = r["relight_ms"]["median"]
        print(f"{side} run {i}: " + ", ".join(f"{k} {v:.1f} ms" for k, v in row.items()))
        for k, v in row.items():
            medians.setdefault((side, k), []).append(v)
print("new / old (medians of the runs): " + ", ".join(
    f"{k} {statistics.median(medians[('new', k)]) / statistics.median(medians[('old', k)]):.2f}"
    for k in stages + ["relight"]))
PY
