#!/usr/bin/env python3
"""Renders a fixed set of frames with `svogi render` and prints a SHA-256 of each image, so that
a change that must leave every image the same (a refactoring: issue 27) can be checked bit for
bit against the code before it.

Usage:
  image_fingerprints.py --svogi BUILD/tools/svogi --out DIR     render, write DIR/fingerprints.txt
  image_fingerprints.py --compare A/fingerprints.txt B/fingerprints.txt

The set covers both volumes, every mode, the shadow sources, isotropic filtering, more bounces,
both voxelizers and modes, the full plan, interleaved cones off, an emissive and textured glTF
scene, a dynamic object over a sequence, and Sponza (when ../shared has it), at 32^3 and 64x64
so that it runs in a few minutes on llvmpipe. The octree's node placement differs from run to run (atomic allocation order), so its images
differ between two runs of the same binary in the last bits (1e-6 of the peak); the dense
volume's are the same bit for bit. --compare prints how far each differing image is apart.
The hash is of the EXR's pixels (linear float32,
read with Mitsuba's Bitmap, so run it with the project's .venv: .venv/bin/python), not of the
file, whose metadata changes from run to run.
"""
import argparse
import hashlib
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SPONZA = ROOT.parent / "shared" / "scenes" / "sponza" / "sponza.gltf"
BUNNY = ROOT / "data" / "meshes" / "bunny00.off"
SMALL = ["--res", "32", "--size", "64x64"]


def cases():
    for volume in ("octree", "dense"):
        for mode in ("gi", "direct", "indirect", "specular", "ao", "phong", "voxels"):
            yield f"cornell-{volume}-{mode}", ["cornell", "--volume", volume, "--mode", mode]
        base = ["cornell", "--insert", str(BUNNY), "--volume", volume]
        yield f"bunny-{volume}-gi", base
        yield f"bunny-{volume}-cones", base + ["--shadows", "cones"]
        yield f"bunny-{volume}-unshadowed", base + ["--shadows", "none", "--mode", "direct"]
        yield f"bunny-{volume}-isotropic", base + ["--isotropic"]
        yield f"bunny-{volume}-bounces3", base + ["--bounces", "3"]
        yield f"bunny-{volume}-conservative", base + ["--voxelize", "conservative"]
        yield f"bunny-{volume}-compute", base + ["--voxelizer", "compute"]
        yield f"bunny-{volume}-fullplan", base + ["--full-plan"]
        yield f"bunny-{volume}-shared-cones", base + ["--no-interleaved-cones", "--cones", "9"]
        yield f"bunny-{volume}-sphere-light", base + ["--light", "0,0.4,0.2,0.3,0.05",
                                                        "--mode", "gi"]
        yield f"cornell-{volume}-dynamic", ["cornell", "--volume", volume, "--dynamic",
                                            "short_block", "--path", "0,0,0;0.06,0,0.03",
                                            "--frames", "4"]
        yield f"cornell-{volume}-dynamic-full", ["cornell", "--volume", volume, "--dynamic",
                                                 "short_block", "--path", "0,0,0;0.06,0,0.03",
                                                 "--frames", "3", "--dynamic-update", "full"]
        if SPONZA.exists():
            yield f"sponza-{volume}-gi", [str(SPONZA), "--volume", volume, "--eye",
                                          "-11,1.8,-0.4", "--target", "4,4,-0.4", "--fov", "65"]


def pixel_digest(image: Path) -> str:
    import mitsuba
    import numpy
    if not mitsuba.variant():
        mitsuba.set_variant("scalar_rgb")
    pixels = numpy.ascontiguousarray(numpy.array(mitsuba.Bitmap(str(image)), dtype=numpy.float32))
    return hashlib.sha256(str(pixels.shape).encode() + pixels.tobytes()).hexdigest()


def render(svogi: Path, out: Path) -> int:
    out.mkdir(parents=True, exist_ok=True)
    lines, failed = [], 0
    all_cases = list(cases())
    start = time.time()
    for index, (name, args) in enumerate(all_cases, 1):
        image = out / f"{name}.exr"
        command = [str(svogi), "render", *args, *SMALL, "--out", str(image)]
        result = subprocess.run(command, capture_output=True, text=True)
        if result.returncode != 0:
            failed += 1
            lines.append(f"{name} FAILED {result.returncode}")
            print(f"[{index}/{len(all_cases)}] {name}: failed\n{result.stderr}", file=sys.stderr)
            continue
        digest = pixel_digest(image)
        lines.append(f"{name} {digest}")
        print(f"[{index}/{len(all_cases)}] {name} {digest[:16]} ({time.time() - start:.0f} s)",
              flush=True)
    (out / "fingerprints.txt").write_text("\n".join(lines) + "\n")
    return 1 if failed else 0


def difference(a: Path, b: Path) -> str:
    """How far two images are apart: the largest absolute difference of a channel, relative to
    the first image's peak, and how many pixels differ."""
    import mitsuba
    import numpy
    if not mitsuba.variant():
        mitsuba.set_variant("scalar_rgb")
    if not a.exists() or not b.exists():
        return "an image is missing"
    x = numpy.array(mitsuba.Bitmap(str(a)), dtype=numpy.float64)
    y = numpy.array(mitsuba.Bitmap(str(b)), dtype=numpy.float64)
    if x.shape != y.shape:
        return f"sizes {x.shape} and {y.shape}"
    d = numpy.abs(x - y)
    peak = max(float(x.max()), 1e-30)
    return (f"largest difference {d.max():.3g} ({d.max() / peak:.2g} of the peak), "
            f"{int((d.max(axis=2) > 0).sum())} of {d.shape[0] * d.shape[1]} pixels")


def compare(a: Path, b: Path) -> int:
    def read(p):
        return dict(line.split(" ", 1) for line in p.read_text().splitlines() if line)
    first, second = read(a), read(b)
    differ = [n for n in first if first[n] != second.get(n)]
    missing = [n for n in second if n not in first]
    for name in differ:
        print(f"differs: {name}: {difference(a.parent / f'{name}.exr', b.parent / f'{name}.exr')}")
    for name in missing:
        print(f"only in {b}: {name}")
    print(f"{len(first) - len(differ)} of {len(first)} images the same bit for bit")
    return 1 if differ or missing else 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--svogi", type=Path)
    parser.add_argument("--out", type=Path)
    parser.add_argument("--compare", nargs=2, type=Path)
    args = parser.parse_args()
    if args.compare:
        return compare(*args.compare)
    if not args.svogi or not args.out:
        parser.error("--svogi and --out, or --compare A B")
    return render(args.svogi, args.out)


if __name__ == "__main__":
    sys.exit(main())
