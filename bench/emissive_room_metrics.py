#!/usr/bin/env python3
"""The figures of bench/README.md "Issue 25" from the images bench/emissive_room.sh made in DIR:

- the panel's emitted radiance seen head-on (camera 1): the mean over the pixels whose centre
  ray hits the panel (found geometrically from the camera, not from the image), for svogi and
  the reference, against the texture's mean times the strength (what the file describes) and the
  factor times the strength (what svogi did before issue 25); the emitted power pi * L * A;
- the room (camera 0) against the references of max_depth 3 and 4: FLIP (LDR and HDR), relMSE,
  the mean ratio, per volume and bounce count, with the frame's stage time (CPU wall clock: llvmpipe's timer queries read ~0).
Also writes DIR/emissive_room.png: the room, svogi octree 2 bounces beside the reference.
"""
import json
import math
import sys

import numpy as np

sys.path.insert(0, "tools")
sys.path.insert(0, "bench")
from svogi_reference.image_error import errors, luminance  # noqa: E402
from svogi_reference.mitsuba_render import read_exr  # noqa: E402
import emissive_room as room  # noqa: E402

d = sys.argv[1].rstrip("/") + "/"


def panel_mask(width: int, height: int) -> np.ndarray:
    """Pixels of camera 1 whose centre ray hits the panel: the camera at PANEL_CAMERA_EYE looks
    along -x (right = -z, up = +y) at the plane x = PANEL_CENTRE.x."""
    ex, ey, ez = room.PANEL_CAMERA_EYE
    cx, cy, cz = room.PANEL_CENTRE
    t = ex - cx
    tan_half = math.tan(room.PANEL_CAMERA_YFOV / 2)
    px = (np.arange(width) + 0.5) / width * 2 - 1
    py = 1 - (np.arange(height) + 0.5) / height * 2
    y = ey + py[:, None] * tan_half * t
    z = ez - px[None, :] * tan_half * (width / height) * t
    h = room.PANEL_SIZE / 2
    return (np.abs(y - cy) < h) & (np.abs(z - cz) < h)


texture = room.panel_texture()
mean_texel = float((texture[..., 0] == 255).mean())
described = mean_texel * room.EMISSIVE_STRENGTH
area = room.PANEL_SIZE ** 2
print(f"panel: texture mean {mean_texel:.4f}, strength {room.EMISSIVE_STRENGTH}: radiance the "
      f"file describes {described:.4f} (the factor alone {room.EMISSIVE_STRENGTH:.1f}); "
      f"power pi L A = {math.pi * described * area:.4f}")
for name in ("ref_panel", "panel_dense", "panel_octree"):
    img = read_exr(d + name + ".exr")[..., :3]
    mask = panel_mask(img.shape[1], img.shape[0])
    seen = float(luminance(img)[mask].mean())
    print(f"  {name:13s} mean radiance over the panel's {int(mask.sum())} pixels {seen:.4f} "
          f"({seen / described:.4f} of the described); power pi L A = "
          f"{math.pi * seen * area:.4f}")

refs = {k: read_exr(d + f"ref_depth{k}.exr")[..., :3] for k in (3, 4)}
print("room, 64^3, 128x128:")
for volume in ("dense", "octree"):
    for bounces in (1, 2):
        name = f"{volume}_{bounces}"
        img = read_exr(d + name + ".exr")[..., :3]
        report = json.load(open(d + name + ".json"))
        # llvmpipe's timer queries read ~0: the stages' CPU wall time, to compare as ratios.
        stage_ms = sum(s.get("cpu_ms", 0.0) for s in report["timings"])
        for depth, ref in refs.items():
            e = errors(img, ref)
            print(f"  {volume:6s} bounces {bounces} vs max_depth {depth}: FLIP(ldr) "
                  f"{e['flip_ldr']:.3f} FLIP(hdr) {e['flip_hdr']:.3f} relMSE {e['rel_mse']:.4f} "
                  f"mean ratio {e['mean_ratio']:.3f}; stages {stage_ms:.0f} ms (CPU wall)")

try:
    from PIL import Image

    def ldr(x, k):
        x = np.clip(x * k, 0, 1)
        return (np.where(x <= 0.0031308, 12.92 * x, 1.055 * x ** (1 / 2.4) - 0.055) * 255
                + 0.5).astype(np.uint8)
    ref = refs[4]
    k = 1.0 / max(float(np.percentile(luminance(ref), 99.0)), 1e-6)
    ours = read_exr(d + "octree_2.exr")[..., :3]
    side = np.concatenate([ldr(ours, k), ldr(ref, k)], axis=1)
    Image.fromarray(side).resize((side.shape[1] * 2, side.shape[0] * 2), Image.NEAREST).save(
        d + "emissive_room.png")
    print(f"wrote {d}emissive_room.png (svogi octree, 2 bounces | reference max_depth 4)")
except ImportError:
    pass
