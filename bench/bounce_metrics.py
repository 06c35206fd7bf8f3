#!/usr/bin/env python3
"""The table of bench/README.md "Step 10": one and two bounces in the voxels against the
references of max_depth 3 and 4 (bench/bounces.sh makes the images in DIR)."""
import sys, json
sys.path.insert(0, "tools")
from svogi_reference.mitsuba_render import read_exr
from svogi_reference.image_error import errors, luminance
d = sys.argv[1].rstrip("/") + "/"
r2, r3, r4 = (read_exr(d + f"ref{k}.exr")[..., :3] for k in (2, 3, 4))
ind3, ind4 = r3 - r2, r4 - r2
def mean(x): return float(luminance(x).mean())
print(f"reference mean luminance: depth2 {mean(r2):.5f} depth3 {mean(r3):.5f} depth4 {mean(r4):.5f}; indirect 3-2 {mean(ind3):.5f}, 4-2 {mean(ind4):.5f}")
for v in ("dense", "octree"):
    for b in (1, 2):
        gi = read_exr(d + f"gi_{v}_{b}.exr")[..., :3]
        ind = read_exr(d + f"indirect_{v}_{b}.exr")[..., :3]
        rep = json.load(open(d + f"gi_{v}_{b}.json"))
        t = rep["timings"]
        ms = {s["stage"]: s["cpu_ms"] for s in t}
        for target, rg, ri in (("depth3", r3, ind3), ("depth4", r4, ind4)):
            e = errors(gi, rg)
            print(f"{v} bounces {b} vs {target}: indirect ratio {mean(ind)/mean(ri):.3f}, FLIP(ldr) {e['flip_ldr']:.3f}, relMSE {e['rel_mse']:.4f}")
        bounce_mib = rep["memory_bytes"].get("voxel_bounce", 0) / 1048576.0
        print(f"   voxel_bounce {bounce_mib:.2f} MiB; stages ms: "
              + ", ".join(f"{k} {v2:.0f}" for k, v2 in ms.items()))
