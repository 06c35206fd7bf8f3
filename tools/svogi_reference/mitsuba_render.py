"""Renders a scene written by `svogi export --mitsuba DIR` with Mitsuba 3's path tracer.

The variant is llvm_ad_rgb where Debian's libLLVM 19 is installed (the system's LLVM 15 makes
Dr.Jit abort; DRJIT_LIBLLVM_PATH points at 19), else scalar_rgb (about 2.7x slower). A render
runs in passes of at most `pass_spp` samples per pixel, each with its own seed, so that it can
show progress and keep the mean of the first half of the passes: the same render at half the
sample count, whose error against the full one is the reference's own noise.

References are cached by a hash of the exported scene's files (scene.xml, meshes/, textures/;
not svogi_export.json, which names the source path) and the render settings.

render_aov() renders the same scene with Mitsuba's `aov` integrator (albedo, shading normal and
position of the first hit), with the scene's own sensor, film and pixel filter so that its
pixels line up with the reference's: image_error.flat_regions() finds flat one-material regions
in it. Cached beside the references under a key of its own.
"""

from __future__ import annotations

import hashlib
import json
import os
import sys
import time
from dataclasses import dataclass, asdict
from pathlib import Path

import numpy as np

LIBLLVM_CANDIDATES = ["/usr/lib/x86_64-linux-gnu/libLLVM-19.so",
                      "/usr/lib/x86_64-linux-gnu/libLLVM.so.19.1",
                      "/usr/lib/aarch64-linux-gnu/libLLVM-19.so"]
CACHE_FORMAT = "svogi-reference/1"

_mi = None  # mitsuba, imported once with its variant set


def mitsuba(variant: str | None = None):
    """The mitsuba module with a variant set and the svogi_spot emitter registered."""
    global _mi
    if _mi is not None:
        return _mi
    if "DRJIT_LIBLLVM_PATH" not in os.environ:
        for candidate in LIBLLVM_CANDIDATES:
            if Path(candidate).exists():
                os.environ["DRJIT_LIBLLVM_PATH"] = candidate
                break
    import mitsuba as mi
    if variant is None:
        variant = "llvm_ad_rgb" if "DRJIT_LIBLLVM_PATH" in os.environ else "scalar_rgb"
    mi.set_variant(variant)
    _register_svogi_spot(mi)
    _mi = mi
    return mi


def _register_svogi_spot(mi):
    import drjit as dr

    class SvogiSpot(mi.Emitter):
        """svogi's spot light (shaders/include/light_eval.glsl): intensity x t^exponent,
        t = saturate((cos(angle to axis) - cos_outer) / max(0.001, cos_inner - cos_outer)), from
        a point. Mitsuba's own `spot` falls off linearly in angle instead."""

        def __init__(self, props):
            super().__init__(props)
            self.position = mi.ScalarPoint3f(props["position"])
            self.axis = dr.normalize(mi.ScalarVector3f(props["direction"]))
            self.intensity = mi.ScalarColor3f(props["intensity"])
            self.cos_inner = float(props.get("cos_inner", 1.0))
            self.cos_outer = float(props.get("cos_outer", 0.70710678))
            self.exponent = float(props.get("exponent", 2.0))
            self.m_flags = mi.EmitterFlags.DeltaPosition

        def _arriving(self, p):
            v = mi.Point3f(self.position) - p
            d2 = dr.squared_norm(v)
            dist = dr.sqrt(d2)
            d = v / dist
            cos_axis = dr.dot(mi.Vector3f(self.axis), -d)
            t = dr.clip((cos_axis - self.cos_outer) /
                        max(1e-3, self.cos_inner - self.cos_outer), 0.0, 1.0)
            radiance = mi.Color3f(self.intensity) * dr.power(t, self.exponent) / dr.maximum(d2, 1e-8)
            return d, dist, radiance

        def sample_direction(self, it, sample, active=True):
            d, dist, weight = self._arriving(it.p)
            ds = dr.zeros(mi.DirectionSample3f)
            ds.p = mi.Point3f(self.position)
            ds.d = d
            ds.dist = dist
            ds.pdf = 1.0
            ds.delta = True
            ds.time = it.time
            ds.emitter = mi.EmitterPtr(self)
            return ds, dr.select(active, weight, 0.0)

        def pdf_direction(self, it, ds, active=True):
            return mi.Float(0.0)

        def eval_direction(self, it, ds, active=True):
            return dr.select(active, self._arriving(it.p)[2], 0.0)

        def eval(self, si, active=True):
            return mi.Spectrum(0.0)

        def sample_ray(self, time, sample1, sample2, sample3, active=True):
            raise NotImplementedError("svogi_spot: light tracing (particle integrators) is not supported")

        def bbox(self):
            return mi.ScalarBoundingBox3f(self.position)

        def traverse(self, callback):
            pass

        def to_string(self):
            return f"SvogiSpot[position={self.position}, exponent={self.exponent}]"

    mi.register_emitter("svogi_spot", lambda props: SvogiSpot(props))


@dataclass(frozen=True)
class RenderSettings:
    spp: int = 1024
    max_depth: int = 3  # 2: emission and direct light; 3: plus one diffuse bounce
    pass_spp: int = 256
    seed: int = 0


def scene_hash(folder: Path) -> str:
    """sha256 over the exported scene's files, with their paths relative to the folder."""
    h = hashlib.sha256()
    files = [folder / "scene.xml"]
    for sub in ("meshes", "textures"):
        if (folder / sub).is_dir():
            files += sorted(p for p in (folder / sub).rglob("*") if p.is_file())
    for f in files:
        h.update(str(f.relative_to(folder)).encode())
        h.update(b"\0")
        h.update(f.read_bytes())
    return h.hexdigest()


def cache_key(folder: Path, settings: RenderSettings) -> str:
    s = json.dumps({"format": CACHE_FORMAT, "scene": scene_hash(folder), **asdict(settings)},
                   sort_keys=True)
    return hashlib.sha256(s.encode()).hexdigest()[:20]


def read_exr(path: Path) -> np.ndarray:
    """An EXR as an HxWx3 float32 array (alpha dropped). Read by Mitsuba, not by FLIP's own
    reader, which misreads PIZ-compressed files."""
    mi = mitsuba()
    return np.array(mi.Bitmap(str(path)), dtype=np.float32)[..., :3]


def write_exr(path: Path, rgb: np.ndarray) -> None:
    mi = mitsuba()
    path.parent.mkdir(parents=True, exist_ok=True)
    mi.Bitmap(np.ascontiguousarray(rgb, dtype=np.float32)).write(str(path))


@dataclass
class Reference:
    image: np.ndarray       # HxWx3, linear
    half: np.ndarray        # the mean of the first half of the passes
    info: dict              # settings, time, variant, key


def render_reference(folder: Path, settings: RenderSettings, caches: list[Path],
                     log=print) -> Reference:
    """The reference of the exported scene in `folder`: from the first cache that has it, else
    rendered and stored in caches[0]."""
    folder = Path(folder)
    if not (folder / "scene.xml").is_file():
        raise SystemExit(f"{folder}: no scene.xml (write one with svogi export SCENE --mitsuba {folder})")
    if settings.spp < 2 or settings.pass_spp < 1 or settings.max_depth < 1:
        raise SystemExit(f"bad settings {settings}: need spp >= 2, pass_spp >= 1, max_depth >= 1")
    key = cache_key(folder, settings)
    for cache in caches:
        meta = Path(cache) / f"{key}.json"
        if meta.is_file():
            info = json.loads(meta.read_text())
            log(f"reference {key}: cached in {cache} ({info['spp']} spp, max_depth {info['max_depth']})")
            return Reference(read_exr(Path(cache) / f"{key}.exr"),
                             read_exr(Path(cache) / f"{key}_half.exr"), info)

    mi = mitsuba()
    scene = mi.load_file(str(folder / "scene.xml"), spp=settings.pass_spp,
                         max_depth=settings.max_depth)
    export = json.loads((folder / "svogi_export.json").read_text()) \
        if (folder / "svogi_export.json").is_file() else {}
    integrator_type = export.get("integrator", "path")
    integrator = mi.load_dict({"type": integrator_type, "max_depth": settings.max_depth})
    passes = []
    left = settings.spp
    while left > 0:
        passes.append(min(settings.pass_spp, left))
        left -= passes[-1]
    if len(passes) < 2:  # the half-sample image needs two passes
        passes = [settings.spp // 2, settings.spp - settings.spp // 2]
    total = None
    half = None
    done = 0
    start = time.time()
    for i, n in enumerate(passes):
        img = np.array(mi.render(scene, integrator=integrator, spp=n,
                                 seed=settings.seed * 100003 + i), dtype=np.float64)[..., :3]
        total = img * n if total is None else total + img * n
        done += n
        if i == (len(passes) - 1) // 2:
            half = total / done
        elapsed = time.time() - start
        log(f"  reference pass {i + 1}/{len(passes)}: {done}/{settings.spp} spp, {elapsed:.0f} s, "
            f"about {elapsed / done * (settings.spp - done):.0f} s left")
    image = (total / done).astype(np.float32)
    info = {"format": CACHE_FORMAT, "key": key, "scene": export.get("scene", folder.name),
            "integrator": integrator_type, "variant": mi.variant(), "seconds": time.time() - start,
            "half_spp": sum(passes[: (len(passes) - 1) // 2 + 1]), **asdict(settings)}
    cache = Path(caches[0])
    write_exr(cache / f"{key}.exr", image)
    write_exr(cache / f"{key}_half.exr", half.astype(np.float32))
    (cache / f"{key}.json").write_text(json.dumps(info, indent=2) + "\n")
    log(f"reference {key}: {settings.spp} spp in {info['seconds']:.0f} s ({mi.variant()}), "
        f"stored in {cache}")
    return Reference(image, half.astype(np.float32), info)


@dataclass(frozen=True)
class AovSettings:
    spp: int = 16  # the AOVs have no noise inside a surface: samples only average at its edges
    seed: int = 0
    aovs: str = "albedo:albedo,normal:sh_normal,position:position"


AOV_NAMES = ("albedo", "normal", "position")


@dataclass
class Aov:
    albedo: np.ndarray      # HxWx3, the first hit's diffuse reflectance (0 where nothing is hit)
    normal: np.ndarray      # HxWx3, its shading normal in world space (the pixel's mean)
    position: np.ndarray    # HxWx3, its world-space position (the pixel's mean)
    info: dict


def render_aov(folder: Path, caches: list[Path], settings: AovSettings = AovSettings(),
               log=print) -> Aov:
    """The albedo, shading normal and position AOVs of the exported scene in `folder`: from the
    first cache that has them, else rendered and stored in caches[0]."""
    folder = Path(folder)
    if not (folder / "scene.xml").is_file():
        raise SystemExit(f"{folder}: no scene.xml (write one with svogi export SCENE --mitsuba {folder})")
    if settings.spp < 1:
        raise SystemExit(f"bad AOV settings {settings}: need spp >= 1")
    key = cache_key(folder, settings)
    for cache in caches:
        meta = Path(cache) / f"{key}.json"
        if meta.is_file():
            info = json.loads(meta.read_text())
            if info.get("kind") != "aov":
                continue
            log(f"AOVs {key}: cached in {cache}")
            return Aov(*(read_exr(Path(cache) / f"{key}_{name}.exr") for name in AOV_NAMES), info)

    mi = mitsuba()
    start = time.time()
    scene = mi.load_file(str(folder / "scene.xml"), spp=settings.spp)
    integrator = mi.load_dict({"type": "aov", "aovs": settings.aovs})
    mi.render(scene, integrator=integrator, spp=settings.spp, seed=settings.seed)
    # The developed film names its channels ("albedo.R", "normal.X", ...); split by name rather
    # than trust the tensor's channel order.
    channels = {name: np.array(bitmap, dtype=np.float32)[..., :3]
                for name, bitmap in scene.sensors()[0].film().bitmap().split()}
    missing = [name for name in AOV_NAMES if name not in channels]
    if missing:
        raise RuntimeError(f"{folder}: the aov integrator gave no {missing} (channels: {sorted(channels)})")
    info = {"format": CACHE_FORMAT, "kind": "aov", "key": key,
            "scene": folder.name, "variant": mi.variant(), "seconds": time.time() - start,
            **asdict(settings)}
    cache = Path(caches[0])
    for name in AOV_NAMES:
        write_exr(cache / f"{key}_{name}.exr", channels[name])
    (cache / f"{key}.json").write_text(json.dumps(info, indent=2) + "\n")
    log(f"AOVs {key}: {settings.spp} spp in {info['seconds']:.1f} s, stored in {cache}")
    return Aov(*(channels[name] for name in AOV_NAMES), info)


def progress(message: str) -> None:
    print(message, file=sys.stderr, flush=True)
