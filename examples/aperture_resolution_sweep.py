"""Cone aperture and voxel resolution against a path-traced reference: error against time.

  .venv/bin/python examples/aperture_resolution_sweep.py [OUT.png]   (docs/python.md)
"""
import pathlib
import subprocess
import sys

import matplotlib.pyplot as plt
import svogi

root = pathlib.Path(__file__).resolve().parents[1]
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else root / "out/aperture_resolution_sweep.png")
scene, size = svogi.cornell_box(), (128, 128)
folder = root / "out" / "sweep_reference"
svogi.export_mitsuba(scene, folder, size=size)  # the reference: Mitsuba's path tracer, cached
subprocess.run([sys.executable, root / "tools/reference.py", "render", folder, "--spp", "512",
                "--out", folder / "reference.exr"], check=True)
reference = svogi.read_image(folder / "reference.exr")
software = "llvmpipe" in svogi.device()["renderer"]  # its timer queries do not time the work
clock = "cpu_ms_total" if software else "gpu_ms_total"
for res in (16, 32, 64):
    points = []
    for aperture in (30, 45, 60, 90):
        renderer = svogi.Renderer(scene, res=res, aperture=aperture, size=size, mode="gi")
        image = renderer.render()  # one frame from nothing: voxelize, build, inject, trace
        ms = sum(t[clock] for t in renderer.stage_times().values())
        points.append((ms, svogi.relative_mse(image, reference), aperture))
        print(f"res {res} aperture {aperture}: {ms:.0f} ms, relative MSE {points[-1][1]:.5f}")
    plt.plot([p[0] for p in points], [p[1] for p in points], "o", label=f"{res}^3")
    for ms, error, aperture in points:
        plt.annotate(f"{aperture}°", (ms, error), fontsize=7)
plt.xlabel(f"time of the frame, ms ({'CPU wall clock' if software else 'GPU timer queries'})")
plt.ylabel("relative MSE against the path tracer")
plt.title(f"Cornell box, octree, {svogi.device()['renderer']}", fontsize=9)
plt.legend(title="voxels")
plt.savefig(out, dpi=150)
print(f"wrote {out}")
