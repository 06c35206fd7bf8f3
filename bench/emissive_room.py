#!/usr/bin/env python3
"""Writes the emissive room of issue 25 (bench/emissive_room.sh): a closed 2 m room lit only by
an emissive-textured panel on its left wall, with a normal-mapped back wall and a white block.

    emissive_room.py OUT_DIR        writes OUT_DIR/emissive_room.gltf, .bin and three PNGs

What it exercises in the glTF loader and the renderer: an emissive texture (a pattern whose mean
is known exactly, so that the emitted total is the texture's mean times the panel's area times
the factor, not the factor times the area), KHR_materials_emissive_strength, a normal texture
with no TANGENT attribute (svogi generates the tangents), a metallic-roughness texture, and a
sampler per texture. Sponza (../shared) has base-colour textures only.

The panel's texture is 64 x 64 sRGB: 0 or 255 per texel, a ring and bars; the script prints the
fraction of white texels, which is the texture's linear mean (sRGB 0 and 255 decode to 0 and 1).
"""

from __future__ import annotations

import base64
import json
import struct
import sys
from pathlib import Path

import numpy as np
from PIL import Image

PANEL_SIZE = 0.8          # metres, square
PANEL_CENTRE = (-0.999, 1.2, -0.2)
EMISSIVE_STRENGTH = 6.0   # KHR_materials_emissive_strength, factor (1, 1, 1)
RIDGES = 8                # vertical ridges of the back wall's normal map
PANEL_CAMERA_EYE = (0.0, 1.2, -0.2)  # camera 1: 0.999 m in front of the panel's centre
PANEL_CAMERA_YFOV = 1.0472            # 60 degrees, square image


def panel_texture() -> np.ndarray:
    """A ring and three bars, white on black: its mean is not 0.5, so a renderer that uses the
    factor alone is off by the factor 1 / mean."""
    n = 64
    y, x = np.mgrid[0:n, 0:n] + 0.5
    r = np.hypot(x - n / 2, y - n / 2)
    ring = (r > 18) & (r < 26)
    bars = ((x > 28) & (x < 36) & (y > 8) & (y < 56)) | ((y > 28) & (y < 36) & (x > 14) & (x < 50))
    white = ring | bars
    rgb = np.zeros((n, n, 3), np.uint8)
    rgb[white] = 255
    return rgb


def normal_texture() -> np.ndarray:
    """Tangent-space normals of vertical ridges: n = normalize(0.6 sin(2 pi k u), 0, 1)."""
    n = 128
    u = (np.arange(n) + 0.5) / n
    nx = 0.6 * np.sin(2 * np.pi * RIDGES * u)
    length = np.sqrt(nx * nx + 1.0)
    rgb = np.zeros((n, n, 3), np.uint8)
    rgb[..., 0] = np.round((nx / length * 0.5 + 0.5) * 255)[None, :]
    rgb[..., 1] = 128
    rgb[..., 2] = np.round((1.0 / length * 0.5 + 0.5) * 255)[None, :]
    return rgb


def roughness_texture() -> np.ndarray:
    """The floor's metallic-roughness texture: G (roughness) 0.35 and 1 in 8 x 8 tiles, B 0."""
    n = 64
    y, x = np.mgrid[0:n, 0:n]
    tile = ((x // 8) + (y // 8)) % 2 == 0
    rgb = np.zeros((n, n, 3), np.uint8)
    rgb[..., 1] = np.where(tile, 90, 255)
    return rgb


class Writer:
    def __init__(self):
        self.data = bytearray()
        self.gltf = {"asset": {"version": "2.0", "generator": "svogi bench/emissive_room.py"},
                     "buffers": [], "bufferViews": [], "accessors": [], "meshes": [],
                     "nodes": [], "materials": [], "textures": [], "images": [],
                     "samplers": [{"magFilter": 9729, "minFilter": 9987, "wrapS": 10497,
                                   "wrapT": 10497}],
                     "scenes": [{"nodes": []}], "scene": 0,
                     "extensionsUsed": ["KHR_materials_emissive_strength"]}

    def accessor(self, values: np.ndarray, kind: str, target: int, minmax: bool = False) -> int:
        while len(self.data) % 4:
            self.data.append(0)
        raw = values.astype(np.uint32 if kind == "SCALAR" else np.float32).tobytes()
        self.gltf["bufferViews"].append({"buffer": 0, "byteOffset": len(self.data),
                                         "byteLength": len(raw), "target": target})
        self.data += raw
        acc = {"bufferView": len(self.gltf["bufferViews"]) - 1,
               "componentType": 5125 if kind == "SCALAR" else 5126,
               "count": int(values.shape[0]), "type": kind}
        if minmax:
            acc["min"] = values.min(axis=0).tolist()
            acc["max"] = values.max(axis=0).tolist()
        self.gltf["accessors"].append(acc)
        return len(self.gltf["accessors"]) - 1

    def texture(self, name: str, rgb: np.ndarray, out: Path) -> int:
        Image.fromarray(rgb).save(out / name)
        self.gltf["images"].append({"uri": name})
        self.gltf["textures"].append({"source": len(self.gltf["images"]) - 1, "sampler": 0})
        return len(self.gltf["textures"]) - 1

    def material(self, **m) -> int:
        self.gltf["materials"].append(m)
        return len(self.gltf["materials"]) - 1

    def quad(self, name: str, corner, edge_u, edge_v, material: int):
        """A quad corner + s edge_u + t edge_v, uv (s, 1 - t) (glTF's v points down the image),
        its normal edge_u x edge_v (counter-clockwise seen from the front)."""
        corner, edge_u, edge_v = (np.asarray(a, np.float64) for a in (corner, edge_u, edge_v))
        normal = np.cross(edge_u, edge_v)
        normal /= np.linalg.norm(normal)
        st = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], np.float64)
        pos = corner + st[:, :1] * edge_u + st[:, 1:] * edge_v
        uv = np.stack([st[:, 0], 1.0 - st[:, 1]], axis=1)
        self.primitive(name, pos, np.tile(normal, (4, 1)), uv, np.array([0, 1, 2, 0, 2, 3]),
                       material)

    def box(self, name: str, lo, hi, material: int):
        lo, hi = np.asarray(lo, np.float64), np.asarray(hi, np.float64)
        d = hi - lo
        ex, ey, ez = np.diag(d)
        faces = [(lo, ey, ex), (lo + ez, ex, ey), (lo, ez, ey), (lo + ex, ey, ez),
                 (lo, ex, ez), (lo + ey, ez, ex)]
        for i, (c, u, v) in enumerate(faces):
            self.quad(f"{name}_{i}", c, u, v, material)

    def primitive(self, name, pos, nrm, uv, idx, material):
        p = self.accessor(pos, "VEC3", 34962, minmax=True)
        n = self.accessor(nrm, "VEC3", 34962)
        t = self.accessor(uv, "VEC2", 34962)
        i = self.accessor(idx, "SCALAR", 34963)
        self.gltf["meshes"].append({"name": name, "primitives": [{
            "attributes": {"POSITION": p, "NORMAL": n, "TEXCOORD_0": t}, "indices": i,
            "material": material}]})
        self.gltf["nodes"].append({"name": name, "mesh": len(self.gltf["meshes"]) - 1})
        self.gltf["scenes"][0]["nodes"].append(len(self.gltf["nodes"]) - 1)

    def save(self, out: Path, stem: str):
        self.gltf["buffers"] = [{"uri": stem + ".bin", "byteLength": len(self.data)}]
        (out / (stem + ".bin")).write_bytes(bytes(self.data))
        (out / (stem + ".gltf")).write_text(json.dumps(self.gltf, indent=1) + "\n")


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    out = Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    w = Writer()
    panel = panel_texture()
    emissive = w.texture("panel_emissive.png", panel, out)
    normals = w.texture("wall_normal.png", normal_texture(), out)
    rough = w.texture("floor_roughness.png", roughness_texture(), out)
    white = w.material(name="white", pbrMetallicRoughness={
        "baseColorFactor": [0.75, 0.75, 0.75, 1], "metallicFactor": 0, "roughnessFactor": 1})
    wall = w.material(name="normal_mapped_wall", normalTexture={"index": normals},
                      pbrMetallicRoughness={"baseColorFactor": [0.75, 0.75, 0.75, 1],
                                            "metallicFactor": 0, "roughnessFactor": 1})
    floor = w.material(name="floor", pbrMetallicRoughness={
        "baseColorFactor": [0.6, 0.6, 0.6, 1], "metallicFactor": 0, "roughnessFactor": 1,
        "metallicRoughnessTexture": {"index": rough}})
    red = w.material(name="red", pbrMetallicRoughness={
        "baseColorFactor": [0.6, 0.08, 0.06, 1], "metallicFactor": 0, "roughnessFactor": 1})
    light = w.material(name="emissive_panel", emissiveFactor=[1, 1, 1],
                       emissiveTexture={"index": emissive},
                       extensions={"KHR_materials_emissive_strength":
                                   {"emissiveStrength": EMISSIVE_STRENGTH}},
                       pbrMetallicRoughness={"baseColorFactor": [0, 0, 0, 1],
                                             "metallicFactor": 0, "roughnessFactor": 1})
    # The room's inside faces, normals pointing in: x, y, z in [-1, 1] x [0, 2] x [-1, 1].
    w.quad("floor", (-1, 0, 1), (2, 0, 0), (0, 0, -2), floor)
    w.quad("ceiling", (-1, 2, -1), (2, 0, 0), (0, 0, 2), white)
    w.quad("back_wall", (-1, 0, -1), (2, 0, 0), (0, 2, 0), wall)
    w.quad("front_wall", (1, 0, 1), (-2, 0, 0), (0, 2, 0), white)
    w.quad("left_wall", (-1, 0, 1), (0, 0, -2), (0, 2, 0), red)
    w.quad("right_wall", (1, 0, -1), (0, 0, 2), (0, 2, 0), white)
    # The panel, 1 mm in front of the left wall, facing +x.
    cx, cy, cz = PANEL_CENTRE
    h = PANEL_SIZE / 2
    w.quad("emissive_panel", (cx, cy - h, cz + h), (0, 0, -PANEL_SIZE), (0, PANEL_SIZE, 0), light)
    w.box("block", (0.1, 0.0, -0.5), (0.6, 0.7, 0.0), white)
    w.gltf["cameras"] = [{"type": "perspective", "perspective": {
        "yfov": 1.2217, "aspectRatio": 1.0, "znear": 0.01}}, {"type": "perspective",
        "perspective": {"yfov": PANEL_CAMERA_YFOV, "aspectRatio": 1.0, "znear": 0.01}}]
    # At (0.85, 1.05, 0.9) looking at (-0.45, 0.9, -0.85), 70 degrees: the panel, the ridged
    # back wall and the block are in view. A camera looks along its -z.
    eye, target = np.array([0.85, 1.05, 0.9]), np.array([-0.45, 0.9, -0.85])
    f = target - eye
    f /= np.linalg.norm(f)
    right = np.cross(f, [0, 1, 0])
    right /= np.linalg.norm(right)
    up = np.cross(right, f)
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = right, up, -f, eye
    w.gltf["nodes"].append({"name": "camera", "camera": 0, "matrix": m.T.reshape(-1).tolist()})
    w.gltf["scenes"][0]["nodes"].append(len(w.gltf["nodes"]) - 1)
    # Camera 1 looks at the panel head-on (along -x), for its emitted radiance: a rotation of
    # +90 degrees about y turns the camera's -z into -x.
    w.gltf["nodes"].append({"name": "panel_camera", "camera": 1,
                            "translation": list(PANEL_CAMERA_EYE),
                            "rotation": [0.0, float(np.sin(np.pi / 4)), 0.0,
                                         float(np.cos(np.pi / 4))]})
    w.gltf["scenes"][0]["nodes"].append(len(w.gltf["nodes"]) - 1)
    w.save(out, "emissive_room")
    mean = float((panel[..., 0] == 255).mean())
    area = PANEL_SIZE * PANEL_SIZE
    print(f"wrote {out / 'emissive_room.gltf'}: panel texture mean {mean:.6f} (linear), "
          f"area {area:.4f} m^2, emitted radiance mean {mean * EMISSIVE_STRENGTH:.6f} "
          f"(the factor alone: {EMISSIVE_STRENGTH:.1f}), emitted power "
          f"pi * L * A = {np.pi * mean * EMISSIVE_STRENGTH * area:.4f} W per unit colour")
    return 0


if __name__ == "__main__":
    sys.exit(main())
