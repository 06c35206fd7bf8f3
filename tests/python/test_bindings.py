"""The Python module against the command line (docs/python.md): the same frame bit for bit,
an edit in place against a fresh render, the same error text, and no memory growth over a
thousand renders. Run by ctest (python.bindings) with the module's folder on PYTHONPATH and
SVOGI_EXE naming the svogi program of the same build."""
import ctypes
import json

import jsonschema
import numpy as np
import pytest

import svogi
from svogi_cli import ROOT, cli_error, run_cli

REPORT_SCHEMA = json.loads((ROOT / "docs/schemas/render_report.schema.json").read_text())


@pytest.mark.parametrize("volume", ["dense", "octree"])
def test_a_render_equals_svogi_render(tmp_path, volume):
    out = tmp_path / "cli.exr"
    result = run_cli("render", "cornell", "--volume", volume, "--res", "32", "--size", "64x48",
                     "--mode", "gi", "--out", str(out), "--report", str(tmp_path / "cli.json"))
    assert result.returncode == 0, result.stderr
    cli = svogi.read_image(out)

    renderer = svogi.Renderer(svogi.cornell_box(), volume=volume, res=32, size=(64, 48),
                              mode="gi")
    image = renderer.render()
    assert image.dtype == np.float32 and image.shape == (48, 64, 3)
    assert image.mean() > 0.01
    if volume == "dense":
        np.testing.assert_array_equal(image, cli)  # bit for bit
    else:
        # The octree's build sums with float atomics, so two runs of svogi render differ by
        # up to ~1e-4 of the mean (docs/octree.md); the same holds between the two front ends.
        assert svogi.relative_mean_abs_difference(image, cli) < 1e-3
    report = renderer.report()
    jsonschema.validate(report, REPORT_SCHEMA)
    cli_report = json.loads((tmp_path / "cli.json").read_text())
    assert report["schema_version"] == cli_report["schema_version"]
    # svogi render keeps 0.92 of the last frame's indirect light over a sequence; the library,
    # and so Python, keeps none (docs/cone_model.md section 7). One frame has no history.
    assert cli_report["options"]["cone_trace"].pop("temporal_history") == pytest.approx(0.92)
    assert report["options"]["cone_trace"].pop("temporal_history") == 0
    assert report["options"] == cli_report["options"]
    assert report["options"]["volume"] == volume
    ran = [row["stage"] for row in renderer.stage_plan() if row["ran"]]
    times = renderer.stage_times()
    assert "cone_trace" in ran and times["cone_trace"]["cpu_ms"] > 0
    assert [row["stage"] for row in renderer.stage_plan()] == [
        row["stage"] for row in cli_report["stage_plan"]]


def test_settings_change_the_image_as_the_flags_do(tmp_path):
    out = tmp_path / "cli.exr"
    result = run_cli("render", "cornell", "--volume", "dense", "--res", "32", "--size", "48x48",
                     "--mode", "indirect", "--cones", "9", "--aperture", "45",
                     "--no-interleaved-cones", "--out", str(out))
    assert result.returncode == 0, result.stderr
    image = svogi.Renderer(svogi.cornell_box(), volume="dense", res=32, size=(48, 48),
                           mode="indirect", cones=9, aperture=45.0,
                           interleaved_cones=False).render()
    np.testing.assert_array_equal(image, svogi.read_image(out))


def test_a_material_edit_in_place_gives_the_fresh_render_of_the_edited_scene():
    # What the viewer does for a material edit: the shared scene changes, and the pipeline is
    # told (markMaterialsChanged: re-upload, re-voxelize).
    def paint_red_wall_blue(scene):
        red = next(m for m in scene.materials if m.name == "red")
        red.base_color = (0.05, 0.1, 0.7, 1.0)

    scene = svogi.cornell_box()
    renderer = svogi.Renderer(scene, volume="dense", res=32, size=(48, 48))
    before = renderer.render()
    paint_red_wall_blue(renderer.scene)
    renderer.materials_changed()
    edited = renderer.render()

    fresh_scene = svogi.cornell_box()
    paint_red_wall_blue(fresh_scene)
    fresh = svogi.Renderer(fresh_scene, volume="dense", res=32, size=(48, 48)).render()
    np.testing.assert_array_equal(edited, fresh)
    # The wall itself turned blue, and its bleeding with it: blue rose and red fell.
    assert edited[..., 2].mean() > 1.05 * before[..., 2].mean()
    assert edited[..., 0].mean() < 0.95 * before[..., 0].mean()


def test_an_invalid_file_raises_the_command_lines_message(tmp_path):
    bad = tmp_path / "broken.gltf"
    bad.write_text('{"asset": {"version": "2.0"}, "meshes": [')
    expected = cli_error(run_cli("render", str(bad), "--size", "16x16"))
    with pytest.raises(svogi.Error) as raised:
        svogi.load_scene(bad)
    assert str(raised.value) == expected
    assert isinstance(raised.value, RuntimeError)


def test_a_bad_setting_is_named_as_its_keyword():
    expected = cli_error(run_cli("render", "cornell", "--res", "3", "--size", "16x16"))
    assert expected.startswith("--res 3")
    with pytest.raises(svogi.Error) as raised:
        svogi.Renderer(svogi.cornell_box(), res=3)
    assert str(raised.value) == "res=3" + expected[len("--res 3"):]
    with pytest.raises(svogi.Error, match="not a setting"):
        svogi.Renderer(svogi.cornell_box(), resolution=64)


def test_the_aovs_equal_svogi_render_aovs(tmp_path):
    out = tmp_path / "cli_layers.exr"
    result = run_cli("render", "cornell", "--volume", "dense", "--res", "32", "--size", "40x32",
                     "--aovs", str(out))
    assert result.returncode == 0, result.stderr
    cli = svogi.read_channels(out)
    renderer = svogi.Renderer(svogi.cornell_box(), volume="dense", res=32, size=(40, 32))
    renderer.render()
    layers = renderer.aovs()
    assert sorted(layers) == sorted(cli)  # the file keeps its own order (OpenEXR sorts)
    for name in ["R", "G", "B", "direct.R", "indirect.G", "ao.Y", "albedo.R", "N.Z", "Z"]:
        assert layers[name].shape == (32, 40) and layers[name].dtype == np.float32
        np.testing.assert_array_equal(layers[name], cli[name], err_msg=name)
    renderer.write_aovs(tmp_path / "py_layers.exr")
    again = svogi.read_channels(tmp_path / "py_layers.exr")
    for name in layers:
        np.testing.assert_array_equal(again[name], layers[name], err_msg=name)


class MallInfo2(ctypes.Structure):
    _fields_ = [(name, ctypes.c_size_t) for name in (
        "arena", "ordblks", "smblks", "hblks", "hblkhd", "usmblks", "fsmblks", "uordblks",
        "fordblks", "keepcost")]


def live_heap_kib():
    """The bytes allocated and not yet freed, KiB: the sanitizer's own count in a sanitized
    build (its allocator replaces glibc's, and its resident size holds its bookkeeping),
    glibc's mallinfo2 (every arena, in use plus mapped chunks) otherwise."""
    process = ctypes.CDLL(None)
    if hasattr(process, "__sanitizer_get_current_allocated_bytes"):
        counter = process.__sanitizer_get_current_allocated_bytes
        counter.restype = ctypes.c_size_t
        return counter() // 1024
    process.mallinfo2.restype = MallInfo2
    info = process.mallinfo2()
    return (info.uordblks + info.hblkhd) // 1024


def test_a_thousand_renders_do_not_grow_the_process():
    renderer = svogi.Renderer(svogi.cornell_box(), volume="dense", res=16, size=(16, 16))
    for _ in range(100):  # warm up: allocators, driver caches
        renderer.render()
        renderer.report()
    # The live heap after every 100 renders; the bound is on the steps without the largest, for
    # the reason given below.
    start = live_heap_kib()
    heaps = [start]
    for _ in range(9):
        for _ in range(100):
            image = renderer.render()
            renderer.report()
        heaps.append(live_heap_kib())
    render_steps = sorted(b - a for a, b in zip(heaps, heaps[1:]))
    renders_grew = sum(render_steps[:-1])
    assert np.isfinite(image).all()

    # Renderers made and dropped on the one context: each allocates every structure again
    # (the first one of the octree also compiles its programs once). Measured: +142 KiB from
    # the 2nd to the 6th in a release build, +7 KiB under ASan. Once per process, at a renderer
    # that varies from run to run (the 2nd in one local run of three, the 6th in CI), the
    # sanitized build's live heap also steps up by about 24 MB and stays there: a one-time
    # allocation, not a leak. So the bound is on the steps between renderers without the
    # largest one: a leak repeats at every renderer, and the octree alone holds 304 KiB at 16^3
    # (its shadow map 28 MiB), so a structure that each renderer left behind would give 5 x 304
    # KiB over the other five steps and pass the bound.
    sizes = []
    for _ in range(8):
        svogi.Renderer(svogi.cornell_box(), volume="octree", res=16, size=(16, 16)).render()
        sizes.append(live_heap_kib())
    steps = sorted(b - a for a, b in zip(sizes[1:], sizes[2:]))
    renderers_grew = sum(steps[:-1])
    print(f"\nlive heap: {start} KiB after 100 renders; {renders_grew:+} KiB over 900 more "
          f"renders and reports, without the largest step of 100 ({render_steps[-1]:+} KiB); "
          f"renderers made and dropped: {sizes} KiB "
          f"({renderers_grew:+} KiB over the steps from the 2nd to the 8th without the largest, "
          f"{steps[-1]:+} KiB)")
    assert renders_grew < 256
    assert renderers_grew < 1024
