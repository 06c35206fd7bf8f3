"""svogi export --mitsuba against analytic values and against svogi itself (ctest label
"reference"; runs svogi and Mitsuba 3 from .venv at 32x32 to 48x48 pixels).

- A diffuse plane under a point light: every pixel of the reference equals the analytic
  radiance rho/pi * I * h / d^3, computed here with a GL camera of the export's parameters
  (so the camera's orientation, field of view and the light's units are all checked).
- A small emissive sphere lands on the same pixels in svogi's image and in the reference.
- A spot light: svogi's local (phong) view and the reference's direct light agree on a plane,
  which checks the svogi_spot emitter's profile against light_eval.glsl.
"""

from __future__ import annotations

import base64
import json
import math
import os
import struct
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))

from svogi_reference import mitsuba_render  # noqa: E402

SVOGI = os.environ.get("SVOGI_EXE", str(ROOT / "build" / "release" / "tools" / "svogi"))


def run_svogi(*args: str) -> str:
    p = subprocess.run([SVOGI, *args], capture_output=True, text=True, timeout=300)
    if p.returncode != 0:
        raise AssertionError(f"svogi {' '.join(args)} failed ({p.returncode}):\n{p.stdout}\n{p.stderr}")
    return p.stdout


def write_plane_obj(folder: Path, albedo: float, half: float = 5.0) -> Path:
    (folder / "plane.mtl").write_text(f"newmtl grey\nKd {albedo} {albedo} {albedo}\n")
    (folder / "plane.obj").write_text(
        "mtllib plane.mtl\nusemtl grey\n"
        f"v {-half} 0 {-half}\nv {half} 0 {-half}\nv {half} 0 {half}\nv {-half} 0 {half}\n"
        "vn 0 1 0\nf 1//1 4//1 3//1\nf 1//1 3//1 2//1\n")
    return folder / "plane.obj"


def write_sphere_obj(folder: Path, centre, radius: float, emission: float) -> Path:
    (folder / "sphere.mtl").write_text(f"newmtl glow\nKd 0 0 0\nKe {emission} {emission} {emission}\n")
    lines = ["mtllib sphere.mtl", "usemtl glow"]
    rings, segments = 12, 24
    for i in range(rings + 1):
        theta = math.pi * i / rings
        for j in range(segments):
            phi = 2 * math.pi * j / segments
            n = (math.sin(theta) * math.cos(phi), math.cos(theta), math.sin(theta) * math.sin(phi))
            lines.append("v {} {} {}".format(*(c + radius * d for c, d in zip(centre, n))))
            lines.append("vn {} {} {}".format(*n))
    for i in range(rings):
        for j in range(segments):
            a = i * segments + j + 1
            b = i * segments + (j + 1) % segments + 1
            c, d = a + segments, b + segments
            lines += [f"f {a}//{a} {c}//{c} {d}//{d}", f"f {a}//{a} {d}//{d} {b}//{b}"]
    (folder / "sphere.obj").write_text("\n".join(lines) + "\n")
    return folder / "sphere.obj"


def write_plane_and_box_obj(folder: Path) -> Path:
    """A 6 m grey plane at y = 0 and a 0.6 x 1.5 x 0.6 m box standing on it at the origin."""
    corners = [(-3, 0, -3), (3, 0, -3), (3, 0, 3), (-3, 0, 3)]
    box = [(x, y, z) for x in (-0.3, 0.3) for y in (0.0, 1.5) for z in (-0.3, 0.3)]
    lines = ["mtllib box.mtl", "usemtl grey"] + ["v {} {} {}".format(*p) for p in corners + box]
    lines += ["f 1 4 3", "f 1 3 2"]

    def b(x, y, z):
        return 5 + x * 4 + y * 2 + z

    for q in [(b(0, 0, 0), b(0, 0, 1), b(0, 1, 1), b(0, 1, 0)), (b(1, 0, 0), b(1, 1, 0), b(1, 1, 1), b(1, 0, 1)),
              (b(0, 1, 0), b(0, 1, 1), b(1, 1, 1), b(1, 1, 0)), (b(0, 0, 0), b(0, 1, 0), b(1, 1, 0), b(1, 0, 0)),
              (b(0, 0, 1), b(1, 0, 1), b(1, 1, 1), b(0, 1, 1))]:
        lines += [f"f {q[0]} {q[1]} {q[2]}", f"f {q[0]} {q[2]} {q[3]}"]
    (folder / "box.mtl").write_text("newmtl grey\nKd 0.6 0.6 0.6\n")
    (folder / "box.obj").write_text("\n".join(lines) + "\n")
    return folder / "box.obj"


def single_mesh_gltf(attributes: dict, indices: list, material: dict, light: dict,
                     light_node: dict, **extra) -> dict:
    """A glTF document of one mesh (its vertex attributes as lists of tuples, float32, their
    buffers embedded as a data URI) with one material and one KHR_lights_punctual light on a
    node of its own; `extra` adds top-level entries (images, textures)."""
    blob, views, accessors, names = b"", [], [], {}
    for name, values in attributes.items():
        width = len(values[0])
        data = b"".join(struct.pack(f"<{width}f", *v) for v in values)
        accessor = {"bufferView": len(views), "componentType": 5126, "count": len(values),
                    "type": {2: "VEC2", 3: "VEC3"}[width]}
        if name == "POSITION":
            accessor["min"] = [min(v[i] for v in values) for i in range(3)]
            accessor["max"] = [max(v[i] for v in values) for i in range(3)]
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)})
        names[name] = len(accessors)
        accessors.append(accessor)
        blob += data
    index_data = struct.pack(f"<{len(indices)}I", *indices)
    views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(index_data)})
    accessors.append({"bufferView": len(views) - 1, "componentType": 5125, "count": len(indices),
                      "type": "SCALAR"})
    blob += index_data
    return {
        "asset": {"version": "2.0"},
        "extensionsUsed": ["KHR_lights_punctual"],
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
        "bufferViews": views,
        "accessors": accessors,
        "materials": [material],
        "meshes": [{"primitives": [{"attributes": names, "indices": len(accessors) - 1, "material": 0}]}],
        "extensions": {"KHR_lights_punctual": {"lights": [light]}},
        "nodes": [{"mesh": 0}, {**light_node, "extensions": {"KHR_lights_punctual": {"light": 0}}}],
        "scenes": [{"nodes": [0, 1]}],
        "scene": 0,
        **extra,
    }


def write_spot_gltf(folder: Path, albedo: float, intensity: float, height: float) -> Path:
    """A 10 m plane at y = 0 and a spot light `height` above (0.5, 0, 0.3), pointing down."""
    h = 5.0
    gltf = single_mesh_gltf(
        {"POSITION": [(-h, 0, -h), (h, 0, -h), (h, 0, h), (-h, 0, h)], "NORMAL": [(0, 1, 0)] * 4},
        [0, 3, 2, 0, 2, 1],
        {"name": "grey", "pbrMetallicRoughness": {"baseColorFactor": [albedo, albedo, albedo, 1],
                                                  "metallicFactor": 0, "roughnessFactor": 1}},
        {"type": "spot", "intensity": intensity, "color": [1, 1, 1],
         "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.9}},
        # glTF's spot shines along its node's -z: rotated -90 degrees about x, it points down.
        {"translation": [0.5, height, 0.3], "rotation": [-0.70710678, 0, 0, 0.70710678]})
    path = folder / "spot.gltf"
    path.write_text(json.dumps(gltf))
    return path


def downsample(img: np.ndarray, factor: int) -> np.ndarray:
    """Box filter: the mean of each factor x factor block (the reference's pixel filter)."""
    h, w = img.shape[0] // factor, img.shape[1] // factor
    return img.reshape(h, factor, w, factor, -1).mean(axis=(1, 3))


def gl_camera_rays(meta: dict, sub: int) -> tuple[np.ndarray, np.ndarray]:
    """Origin and unit directions (H, W, sub*sub, 3) of an OpenGL camera with the export's
    position, target, up and vertical field of view: pixel (0, 0) at the top left, +x right."""
    cam = meta["camera"]
    w, h = meta["width"], meta["height"]
    eye, target, up = (np.array(cam[k], dtype=np.float64) for k in ("position", "target", "up"))
    forward = (target - eye) / np.linalg.norm(target - eye)
    right = np.cross(forward, up)
    right /= np.linalg.norm(right)
    true_up = np.cross(right, forward)
    t = math.tan(math.radians(cam["yfov_deg"]) / 2)
    offsets = (np.arange(sub) + 0.5) / sub
    px = (np.arange(w)[:, None] + offsets[None, :]).reshape(-1)  # w*sub
    py = (np.arange(h)[:, None] + offsets[None, :]).reshape(-1)
    x = (2 * px / w - 1) * t * w / h
    y = (1 - 2 * py / h) * t
    d = forward[None, None] + x[None, :, None] * right + y[:, None, None] * true_up
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    d = d.reshape(h, sub, w, sub, 3).transpose(0, 2, 1, 3, 4).reshape(h, w, sub * sub, 3)
    return eye, d


class MitsubaExport(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = Path(cls.tmp.name)
        cls.cache = [cls.dir / "cache"]
        mitsuba_render.mitsuba()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def reference(self, folder: Path, spp: int, max_depth: int) -> np.ndarray:
        settings = mitsuba_render.RenderSettings(spp=spp, max_depth=max_depth, pass_spp=spp // 2)
        return mitsuba_render.render_reference(folder, settings, self.cache, log=lambda m: None).image

    def test_plane_under_point_light_matches_the_analytic_radiance(self):
        albedo, intensity = 0.5, 2.0
        light = np.array([0.7, 1.0, 0.3])
        plane = write_plane_obj(self.dir, albedo)
        out = self.dir / "plane_scene"
        run_svogi("export", str(plane), "--mitsuba", str(out), "--size", "48x32",
                  "--light", "0.7,1,0.3,{}".format(intensity), "--no-default-light",
                  "--eye", "-0.4,2.5,2.0", "--target", "0.2,0,0", "--fov", "50")
        meta = json.loads((out / "svogi_export.json").read_text())
        ref = self.reference(out, 512, 2)
        self.assertEqual(ref.shape, (32, 48, 3))

        eye, d = gl_camera_rays(meta, 8)
        t = -eye[1] / d[..., 1]  # every ray meets the plane y = 0 (the camera looks down)
        self.assertTrue(np.all(t > 0))
        p = eye + t[..., None] * d
        inside = np.all(np.abs(p[..., [0, 2]]) <= 5.0, axis=-1)
        v = light - p
        dist = np.linalg.norm(v, axis=-1)
        radiance = albedo / math.pi * intensity * light[1] / dist ** 3 * inside
        analytic = radiance.mean(axis=-1)

        ratio = ref[..., 1] / analytic
        # 512 spp of random pixel positions: about 1% noise where the radiance is steepest.
        self.assertLess(np.abs(ratio - 1).max(), 0.015, f"per-pixel ratio range {ratio.min()}..{ratio.max()}")
        self.assertAlmostEqual(float(ref[..., 1].mean() / analytic.mean()), 1.0, delta=0.002)
        # Grey in, grey out: the light is white and the reflectance the same in r, g and b.
        np.testing.assert_allclose(ref[..., 0], ref[..., 2], rtol=1e-5)

    def test_an_emissive_sphere_lands_on_the_same_pixels_in_both_renderers(self):
        sphere = write_sphere_obj(self.dir, (0.45, 0.25, 0.0), 0.1, 4.0)
        args = [str(sphere), "--eye", "0,0,3", "--target", "0,0,0", "--fov", "30"]
        out = self.dir / "sphere_scene"
        run_svogi("export", *args, "--mitsuba", str(out), "--size", "64x48")
        ref = self.reference(out, 64, 1)  # max_depth 1: what the camera sees emitting
        svogi_exr = self.dir / "sphere_svogi.exr"
        # svogi samples each pixel at its centre: render 4x4 times the pixels and box-filter
        # them down, as the reference's box filter averages over the pixel.
        run_svogi("render", *args, "--size", "256x192", "--mode", "direct", "--res", "32",
                  "--out", str(svogi_exr))
        ours = downsample(mitsuba_render.read_exr(svogi_exr), 4)

        def centroid(img):
            w = img[..., 1].astype(np.float64)
            ys, xs = np.mgrid[0:img.shape[0], 0:img.shape[1]]
            return np.array([(w * xs).sum(), (w * ys).sum()]) / w.sum(), w.sum()

        (c_ref, s_ref), (c_ours, s_ours) = centroid(ref), centroid(ours)
        self.assertGreater(c_ref[0], 40, "the sphere is right of the centre, as placed")
        self.assertLess(c_ref[1], 20, "and above it")
        np.testing.assert_allclose(c_ours, c_ref, atol=0.05)
        self.assertAlmostEqual(s_ours / s_ref, 1.0, delta=0.02)

    def test_the_sun_casts_the_same_shadow_in_both_renderers(self):
        # Every surface is two-sided in both renderers, so only a shadow shows which way the
        # sun shines: a direction of the wrong sign or a mirrored azimuth moves it.
        scene = write_plane_and_box_obj(self.dir)
        args = [str(scene), "--sun", "60,40", "--eye", "0,6,4", "--target", "0,0,0", "--fov", "50"]
        out = self.dir / "sun_scene"
        run_svogi("export", *args, "--mitsuba", str(out), "--size", "64x64")
        ref = self.reference(out, 64, 2)[..., 1]
        svogi_exr = self.dir / "sun_svogi.exr"
        run_svogi("render", *args, "--size", "64x64", "--mode", "direct", "--res", "64",
                  "--out", str(svogi_exr))
        ours = mitsuba_render.read_exr(svogi_exr)[..., 1]
        # The pixels that see the plane (the box in front of some of them is dark on its
        # shaded sides in both renderers alike); the reference's shadow is exactly black.
        eye, d = gl_camera_rays(json.loads((out / "svogi_export.json").read_text()), 1)
        hit = eye + (-eye[1] / d[..., 1])[..., None] * d
        plane = np.all(np.abs(hit[..., 0, [0, 2]]) < 2.95, axis=-1)
        lit = np.median(ref[plane])
        shadow_ref = plane & (ref < 0.5 * lit)
        shadow_ours = plane & (ours < 0.5 * lit)
        self.assertGreater(shadow_ref.sum(), 40, "the box casts a shadow of some size")
        overlap = (shadow_ref & shadow_ours).sum() / (shadow_ref | shadow_ours).sum()
        self.assertGreater(overlap, 0.6, f"shadow overlap (IoU) {overlap:.2f}")
        mirrored = (np.flip(shadow_ref, 1) & shadow_ours).sum() / (shadow_ref | shadow_ours).sum()
        self.assertLess(mirrored, 0.3, "the shadow must not match its mirror image")

    def test_spot_light_profile_matches_svogi_local_shading(self):
        scene = write_spot_gltf(self.dir, 0.6, 3.0, 1.5)
        args = [str(scene), "--eye", "0,4,2.5", "--target", "0.3,0,0", "--fov", "55"]
        out = self.dir / "spot_scene"
        run_svogi("export", *args, "--mitsuba", str(out), "--size", "48x48")
        self.assertIn('type="svogi_spot"', (out / "scene.xml").read_text())
        ref = self.reference(out, 512, 2)
        svogi_exr = self.dir / "spot_svogi.exr"
        run_svogi("render", *args, "--size", "192x192", "--mode", "phong", "--out", str(svogi_exr))
        ours = downsample(mitsuba_render.read_exr(svogi_exr), 4)[..., 1]
        lit = ref[..., 1] > 0.05 * ref[..., 1].max()
        self.assertGreater(lit.sum(), 200)
        # Inside the cone, away from its edge where a pixel straddles the falloff's kink.
        core = ref[..., 1] > 0.3 * ref[..., 1].max()
        ratio = ours[core] / ref[..., 1][core]
        self.assertLess(np.abs(ratio - 1).max(), 0.02, f"ratio {ratio.min()}..{ratio.max()}")
        self.assertAlmostEqual(float(ours[lit].sum() / ref[..., 1][lit].sum()), 1.0, delta=0.01)


if __name__ == "__main__":
    unittest.main()
