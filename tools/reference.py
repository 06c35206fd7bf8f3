#!/usr/bin/env python3
"""The path-traced reference of a scene exported by `svogi export SCENE --mitsuba DIR`.

  .venv/bin/python tools/reference.py render DIR --spp 4096 --max-depth 3 --out ref.exr
  .venv/bin/python tools/reference.py compare IMAGE.exr REFERENCE.exr

render: Mitsuba 3's path tracer (tools/svogi_reference/mitsuba_render.py) with a progress
line per pass; max_depth 2 is emission and direct light, 3 adds one diffuse bounce (the fair
target for one-bounce cone tracing). Cached by a hash of the exported scene and the settings
in --cache (default out/references). --noise also prints the reference's own noise: FLIP of
the half-sample-count render against the full one.
compare: the error metrics of tools/svogi_reference/image_error.py, as JSON.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from svogi_reference import image_error, mitsuba_render  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    r = sub.add_parser("render", help="path-trace an exported scene")
    r.add_argument("folder", type=Path, help="folder written by svogi export --mitsuba")
    r.add_argument("--spp", type=int, default=1024)
    r.add_argument("--max-depth", type=int, default=3)
    r.add_argument("--pass-spp", type=int, default=256, help="samples per pixel per pass")
    r.add_argument("--seed", type=int, default=0)
    r.add_argument("--variant", help="Mitsuba variant (default llvm_ad_rgb if libLLVM 19 is "
                                     "installed, else scalar_rgb)")
    r.add_argument("--cache", type=Path, action="append",
                   help="cache folder (repeatable; new references go to the first)")
    r.add_argument("--out", type=Path, help="also write the reference here (.exr)")
    r.add_argument("--noise", action="store_true", help="print the reference's own noise")
    c = sub.add_parser("compare", help="error of an image against a reference")
    c.add_argument("image", type=Path)
    c.add_argument("reference", type=Path)
    args = parser.parse_args(argv)

    if args.command == "render":
        for name, value in (("--spp", args.spp), ("--max-depth", args.max_depth),
                            ("--pass-spp", args.pass_spp)):
            if value < 1:
                parser.error(f"{name} {value}: must be at least 1")
        mitsuba_render.mitsuba(args.variant)
        caches = args.cache or [ROOT / "out" / "references"]
        settings = mitsuba_render.RenderSettings(spp=args.spp, max_depth=args.max_depth,
                                                 pass_spp=args.pass_spp, seed=args.seed)
        ref = mitsuba_render.render_reference(args.folder, settings, caches,
                                              log=mitsuba_render.progress)
        rgb = ref.image
        print(json.dumps({"key": ref.info["key"], "spp": ref.info["spp"],
                          "max_depth": ref.info["max_depth"], "seconds": ref.info["seconds"],
                          "variant": ref.info["variant"],
                          "mean_rgb": [float(rgb[..., i].mean()) for i in range(3)]}))
        if args.noise:
            e = image_error.errors(ref.half, ref.image)
            print(json.dumps({"noise_half_spp": ref.info["half_spp"], **e}))
        if args.out:
            mitsuba_render.write_exr(args.out, ref.image)
            print(f"wrote {args.out}", file=sys.stderr)
        return 0
    for p in (args.image, args.reference):
        if not p.is_file():
            parser.error(f"{p}: no such file")
    e = image_error.errors(mitsuba_render.read_exr(args.image), mitsuba_render.read_exr(args.reference))
    print(json.dumps(e))
    return 0


if __name__ == "__main__":
    sys.exit(main())
