"""The glTF material features of issue 25 in the Mitsuba export, rendered by Mitsuba 3 and
checked against the CPU rule (core/scene/texture_sampling.hpp, TextureRef::transformUv in
core/scene/scene.cpp), written out here independently of svogi:

- An emissive-textured quad (black base colour, so only its emission is seen), filling a
  64x64 pinhole view head-on: every 16x16 block is its texel, sRGB-decoded, times
  emissiveFactor x emissiveStrength, and the image's mean is the texture's mean times that,
  not the factor (what svogi's export gave before: a uniformly glowing panel).
- The same quad with KHR_texture_transform (offset, rotation, scale) and a mirrored-repeat
  sampler: each pixel is the texel that the CPU rule predicts for its uv.
- A quad with COLOR_0 (linear, varying along x) and a base colour factor under a sun: the
  diffuse radiance is COLOR_0 x factor x E / pi.
- A normal-mapped quad (one normal tilted towards +y, normalScale 0.6) under a sun from -y:
  the diffuse radiance is albedo x E / pi x dot(n, l) with glTF's n = normalize((2c - 1)
  (scale, scale, 1)) in the frame (t, b, n) = (+x, image up +y, +z) of an unmirrored uv layout.
- A metallic-roughness texture of one texel (G, B) renders as the principled BSDF with the
  constant roughness G / 255 x factor and metallic B / 255 x factor (same samples, same image).
"""

from __future__ import annotations

import json
import math
import sys
import tempfile
import unittest
from pathlib import Path

import numpy as np
from PIL import Image as PilImage

sys.path.insert(0, str(Path(__file__).resolve().parent))
import test_mitsuba_export as support  # noqa: E402

# sRGB bytes, row 0 at the top of the image (glTF's v = 0).
TEXELS = np.array([[[230, 40, 40], [40, 230, 40], [40, 40, 230], [230, 230, 40]],
                   [[200, 120, 60], [60, 200, 120], [120, 60, 200], [250, 250, 250]],
                   [[90, 90, 90], [160, 20, 120], [20, 160, 160], [140, 140, 20]],
                   [[255, 128, 0], [0, 128, 255], [128, 255, 0], [60, 60, 60]]], dtype=np.uint8)
EMISSIVE_FACTOR = np.array([1.0, 0.6, 0.8])
EMISSIVE_STRENGTH = 2.5
SIZE = 64
DISTANCE = 3.0
FOV = math.degrees(2 * math.atan(1 / DISTANCE))  # the quad [-1, 1]^2 fills the view exactly


def srgb_to_linear(x: np.ndarray) -> np.ndarray:
    x = np.asarray(x, dtype=np.float64) / 255.0
    return np.where(x <= 0.04045, x / 12.92, ((x + 0.055) / 1.055) ** 2.4)


def quad_gltf(folder: Path, material: dict, extra_attributes: dict | None = None,
              sampler: dict | None = None, light_intensity: float = 1.0) -> Path:
    """A quad [-1, 1]^2 in z = 0 facing +z, uv (0, 0) at its top-left corner, the texture
    TEXELS, a sun along -z."""
    PilImage.fromarray(TEXELS, "RGB").save(folder / "texels.png")
    positions = [(-1, 1, 0), (1, 1, 0), (1, -1, 0), (-1, -1, 0)]
    attributes = {"POSITION": positions, "NORMAL": [(0, 0, 1)] * 4,
                  "TEXCOORD_0": [(0, 0), (1, 0), (1, 1), (0, 1)], **(extra_attributes or {})}
    gltf = support.single_mesh_gltf(
        attributes, [0, 3, 2, 0, 2, 1], material,
        {"type": "directional", "intensity": light_intensity, "color": [1, 1, 1]}, {},
        images=[{"uri": "texels.png"}],
        samplers=[sampler or {}],
        textures=[{"source": 0, "sampler": 0}])
    gltf["extensionsUsed"] += ["KHR_texture_transform", "KHR_materials_emissive_strength"]
    path = folder / "quad.gltf"
    path.write_text(json.dumps(gltf))
    return path


def emissive_material(texture_info: dict) -> dict:
    return {"name": "panel",
            "pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 1], "metallicFactor": 0,
                                     "roughnessFactor": 1},
            "emissiveFactor": EMISSIVE_FACTOR.tolist(), "emissiveTexture": texture_info,
            "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": EMISSIVE_STRENGTH}}}


def pixel_uvs() -> tuple[np.ndarray, np.ndarray]:
    """The quad's (u, v) at the pixels' centres: u along columns (x right), v along rows."""
    centres = (np.arange(SIZE) + 0.5) / SIZE
    return np.meshgrid(centres, centres)


class MitsubaTextures(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = Path(cls.tmp.name)
        support.mitsuba_render.mitsuba()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def export_and_render(self, name: str, scene: Path, spp: int, max_depth: int) -> tuple[np.ndarray, str]:
        out = self.dir / (name + "_mitsuba")
        stdout = support.run_svogi("export", str(scene), "--mitsuba", str(out), "--size", f"{SIZE}x{SIZE}",
                                   "--eye", f"0,0,{DISTANCE}", "--target", "0,0,0", "--fov", str(FOV),
                                   "--no-default-light")
        mr = support.mitsuba_render
        image = mr.render_reference(out, mr.RenderSettings(spp=spp, max_depth=max_depth, pass_spp=spp),
                                    [self.dir / "cache"], log=lambda m: None).image
        return image[..., :3], (out / "scene.xml").read_text() + stdout

    def test_emissive_texture_is_the_radiance_and_its_mean_the_light(self):
        folder = self.dir / "emissive"
        folder.mkdir()
        scene = quad_gltf(folder, emissive_material({"index": 0}), sampler={"magFilter": 9728})  # NEAREST
        image, xml = self.export_and_render("emissive", scene, spp=16, max_depth=1)
        self.assertIn('name="radiance"', xml)
        emission = EMISSIVE_FACTOR * EMISSIVE_STRENGTH
        expected_texels = srgb_to_linear(TEXELS) * emission
        block = SIZE // 4
        for row in range(4):
            for col in range(4):
                pixels = image[row * block:(row + 1) * block, col * block:(col + 1) * block]
                # One pixel in from each block's edge (the box filter's footprint is the pixel).
                np.testing.assert_allclose(pixels[1:-1, 1:-1].mean(axis=(0, 1)), expected_texels[row, col],
                                           rtol=0.01, err_msg=f"texel ({col}, {row})")
        mean = image.reshape(-1, 3).mean(axis=0)
        np.testing.assert_allclose(mean, expected_texels.reshape(-1, 3).mean(axis=0), rtol=0.02)
        # Not the factor: the texture's mean is well below it in every channel.
        self.assertTrue(np.all(mean < 0.75 * emission), (mean, emission))

    def test_texture_transform_reads_the_texel_of_the_cpu_rule(self):
        offset, rotation, scale = (0.3, -0.2), 0.6, (1.7, 1.3)
        folder = self.dir / "transform"
        folder.mkdir()
        info = {"index": 0, "extensions": {"KHR_texture_transform": {
            "offset": list(offset), "rotation": rotation, "scale": list(scale)}}}
        scene = quad_gltf(folder, emissive_material(info),
                          sampler={"magFilter": 9728, "wrapS": 33648, "wrapT": 33648})  # NEAREST, MIRRORED_REPEAT
        image, xml = self.export_and_render("transform", scene, spp=16, max_depth=1)
        self.assertIn('name="to_uv"', xml)
        self.assertIn('value="mirror"', xml)

        # The CPU rule: st = T R S uv (TextureRef::transformUv), nearest texel floor(s w),
        # mirrored repeat on the index (core/scene/texture_sampling.cpp).
        def cell(u, v):
            su, sv = u * scale[0], v * scale[1]
            c, s = math.cos(rotation), math.sin(rotation)
            st = (c * su + s * sv + offset[0], -s * su + c * sv + offset[1])
            return np.floor(st[1] * 4).astype(int), np.floor(st[0] * 4).astype(int)

        def mirror(i, n=4):
            p = np.mod(i, 2 * n)
            return np.where(p < n, p, 2 * n - 1 - p)

        # A pixel is checked where its four corners lie in one texel cell (the cell is convex
        # in uv, an affine image of a square, so the whole pixel does).
        edges = np.arange(SIZE + 1) / SIZE
        corner_u, corner_v = np.meshgrid(edges, edges)
        rows, cols = cell(corner_u, corner_v)
        uniform = np.ones((SIZE, SIZE), bool)
        for dy in (0, 1):
            for dx in (0, 1):
                uniform &= (rows[dy:SIZE + dy, dx:SIZE + dx] == rows[:SIZE, :SIZE]) & \
                           (cols[dy:SIZE + dy, dx:SIZE + dx] == cols[:SIZE, :SIZE])
        self.assertGreater(uniform.sum(), SIZE * SIZE // 2)
        texel_rows, texel_cols = mirror(rows[:SIZE, :SIZE]), mirror(cols[:SIZE, :SIZE])
        expected = srgb_to_linear(TEXELS)[texel_rows, texel_cols] * EMISSIVE_FACTOR * EMISSIVE_STRENGTH
        np.testing.assert_allclose(image[uniform], expected[uniform], rtol=1e-3, atol=1e-4)
        # And the transform matters: without it, most checked pixels would read other texels.
        plain_rows, plain_cols = np.meshgrid(np.arange(SIZE) * 4 // SIZE, np.arange(SIZE) * 4 // SIZE,
                                             indexing="ij")
        self.assertGreater(np.mean((plain_rows != texel_rows) | (plain_cols != texel_cols)), 0.5)

    def test_normal_map_tilts_the_shading_normal_as_gltf_does(self):
        folder = self.dir / "normal"
        folder.mkdir()
        tilt, light_tilt, scale, albedo, irradiance = math.radians(40), math.radians(-30), 0.6, 0.7, 2.0
        texel = np.round((np.array([0.0, math.sin(tilt), math.cos(tilt)]) + 1) / 2 * 255).astype(np.uint8)
        normal_png = folder / "normal.png"
        PilImage.fromarray(np.tile(texel, (2, 2, 1)), "RGB").save(normal_png)
        material = {"name": "bumpy", "pbrMetallicRoughness": {"baseColorFactor": [albedo, albedo, albedo, 1],
                                                              "metallicFactor": 0, "roughnessFactor": 1},
                    "normalTexture": {"index": 1, "scale": scale}}
        scene = quad_gltf(folder, material, light_intensity=irradiance)
        gltf = json.loads(scene.read_text())
        gltf["images"].append({"uri": "normal.png"})
        gltf["textures"].append({"source": 1, "sampler": 0})
        # The sun travels along -(0, sin b, cos b): its node's -z rotated by -b about x.
        gltf["nodes"][1]["rotation"] = [math.sin(-light_tilt / 2), 0, 0, math.cos(-light_tilt / 2)]
        scene.write_text(json.dumps(gltf))
        image, xml = self.export_and_render("normal", scene, spp=16, max_depth=2)
        self.assertIn('type="normalmap"', xml)
        n = (2 * texel.astype(np.float64) / 255.0 - 1) * np.array([scale, scale, 1])
        n /= np.linalg.norm(n)
        to_light = np.array([0, math.sin(light_tilt), math.cos(light_tilt)])
        expected = albedo * irradiance / math.pi * float(n @ to_light)
        flipped_green = albedo * irradiance / math.pi * float(n * np.array([1, -1, 1]) @ to_light)
        unscaled = (2 * texel.astype(np.float64) / 255.0 - 1) @ to_light * albedo * irradiance / math.pi
        # The test tells the bitangent's sign and whether normalScale was applied.
        self.assertGreater(flipped_green - expected, 0.05)
        self.assertGreater(expected - unscaled, 0.05)
        np.testing.assert_allclose(image[4:-4, 4:-4], expected, rtol=0.01)

    def test_metallic_roughness_texture_is_its_channels_times_the_factors(self):
        green, blue, roughness, metallic = 140, 200, 0.8, 0.9
        images = []
        for textured in (True, False):
            folder = self.dir / f"metallic_roughness_{textured}"
            folder.mkdir()
            pbr = {"baseColorFactor": [0.8, 0.6, 0.3, 1]}
            if textured:
                PilImage.fromarray(np.tile(np.array([0, green, blue], np.uint8), (2, 2, 1)), "RGB").save(
                    folder / "mr.png")
                pbr.update(metallicFactor=metallic, roughnessFactor=roughness,
                           metallicRoughnessTexture={"index": 1})
            else:
                pbr.update(metallicFactor=blue / 255 * metallic, roughnessFactor=green / 255 * roughness)
            scene = quad_gltf(folder, {"name": "metal", "pbrMetallicRoughness": pbr}, light_intensity=3.0)
            gltf = json.loads(scene.read_text())
            gltf["images"].append({"uri": "mr.png"})
            gltf["textures"].append({"source": 1, "sampler": 0})
            gltf["nodes"][1]["rotation"] = [math.sin(0.15), 0, 0, math.cos(0.15)]
            scene.write_text(json.dumps(gltf))
            image, xml = self.export_and_render(f"metallic_roughness_{textured}", scene, spp=16, max_depth=2)
            self.assertEqual('name="roughness"><string name="filename"' in xml, textured)
            images.append(image)
        self.assertGreater(images[1].mean(), 0.01)
        np.testing.assert_allclose(images[0], images[1], rtol=1e-3, atol=1e-5)

    def test_vertex_colors_times_the_factor(self):
        folder = self.dir / "colors"
        folder.mkdir()
        left, right = np.array([0.9, 0.2, 0.1]), np.array([0.1, 0.5, 0.8])
        colors = [tuple(left), tuple(right), tuple(right), tuple(left)]  # linear in x
        factor = [0.8, 0.9, 0.5, 1.0]
        material = {"name": "tinted", "pbrMetallicRoughness": {"baseColorFactor": factor,
                                                               "metallicFactor": 0, "roughnessFactor": 1}}
        irradiance = 3.0
        scene = quad_gltf(folder, material, {"COLOR_0": colors}, light_intensity=irradiance)
        image, xml = self.export_and_render("colors", scene, spp=64, max_depth=2)
        self.assertIn('type="mesh_attribute"', xml)
        u, _ = pixel_uvs()
        expected = (left + (right - left) * u[..., None]) * np.array(factor[:3]) * irradiance / math.pi
        np.testing.assert_allclose(image, expected, rtol=0.01, atol=1e-3)


if __name__ == "__main__":
    unittest.main()
