"""The voxelizer's arrays, validate() and the Mitsuba export through the module, against svogi
validate and svogi export of the same build (docs/python.md): the same voxel count and verdict,
attributes that are the surfaces' own, the same files, and the command line's error text."""
import json

import numpy as np
import pytest

import svogi
from svogi_cli import ROOT, cli_error, run_cli

BUNNY = ROOT / "data/meshes/bunny00.off"
# voxelize() and validate() are built with svogi_validation (CGAL and OpenVDB), as svogi validate
# and svogi export are.
needs_validation = pytest.mark.skipif(not hasattr(svogi, "voxelize"),
                                      reason="built without svogi_validation")


@needs_validation
@pytest.mark.parametrize("mode", ["thin", "conservative", "solid"])
def test_occupancy_equals_svogi_validates_count(tmp_path, mode):
    report_file = tmp_path / "cli.json"
    result = run_cli("validate", BUNNY, "--res", 32, "--mode", mode, "--report", report_file,
                     "--quiet")
    assert result.returncode == 0, result.stderr
    cli = json.loads(report_file.read_text())

    scene = svogi.load_scene(BUNNY)
    voxels = svogi.voxelize(scene, res=32, mode=mode)
    assert voxels.occupancy.shape == (32, 32, 32) and voxels.occupancy.dtype == bool
    assert voxels.count == cli["gpu"]["voxels"] > 100
    assert voxels.occupancy.sum() == voxels.count
    assert voxels.coordinates.shape == (voxels.count, 3)
    assert voxels.occupancy[tuple(voxels.coordinates.T)].all()
    assert voxels.origin == pytest.approx(cli["grid"]["origin"], rel=1e-12)
    assert voxels.voxel_size == pytest.approx(cli["grid"]["voxel_size"], rel=1e-12)
    assert (voxels.albedo is None) == (mode == "solid")

    # validate() is the command: the same verdict and, against every reference, the same counts.
    checked = svogi.validate(scene, res=32, mode=mode)
    assert checked["passed"] and checked["verdict"]
    assert checked["summary"].count("\n") > 3
    report = checked["report"]
    assert report["gpu"]["voxels"] == voxels.count
    assert report["references"].keys() == cli["references"].keys()
    for name, reference in cli["references"].items():
        for key in ("reference_voxels", "common", "extra", "missed"):
            assert report["references"][name][key] == reference[key], (name, key)
    assert report["device"] == cli["device"]


@needs_validation
def test_the_attributes_are_those_of_the_surfaces_the_voxels_hold():
    scene = svogi.cornell_box(blocks=False)
    voxels = svogi.voxelize(scene, res=32, mode="thin")
    occupied = voxels.occupancy
    assert voxels.albedo.shape == (32, 32, 32, 4) and voxels.albedo.dtype == np.float32
    assert not voxels.albedo[~occupied].any() and not voxels.normal[~occupied].any()
    assert not voxels.emission[~occupied].any()
    assert np.all(voxels.albedo[occupied][:, 3] == 1.0)  # every material is opaque
    lengths = np.linalg.norm(voxels.normal[occupied], axis=-1)
    assert np.all((np.abs(lengths - 1.0) < 1e-3) | (lengths == 0.0))

    # Each side wall's voxels, away from the edges where walls meet, carry that wall's base
    # colour (quantised to 1/255) and its inward normal.
    materials = {m.name: m for m in scene.materials}
    inner = slice(4, 28)
    wall_of = {}
    for x, inward in ((voxels.coordinates[:, 0].min(), 1.0), (voxels.coordinates[:, 0].max(), -1.0)):
        wall = occupied[x, inner, inner]
        assert wall.mean() > 0.9
        assert np.all(voxels.normal[x, inner, inner][wall][:, 0] * inward > 0.999)
        colours = np.unique(voxels.albedo[x, inner, inner, :3][wall], axis=0)
        assert len(colours) == 1
        name = min(materials, key=lambda n: np.abs(materials[n].base_color[:3] - colours[0]).max())
        assert np.abs(materials[name].base_color[:3] - colours[0]).max() <= 0.5 / 255 + 1e-6
        wall_of[name] = x
    assert sorted(wall_of) == ["green", "red"]
    # The floor: the lowest layer in y, white, its normal up (array axis 1 is y).
    floor_y = voxels.coordinates[:, 1].min()
    floor = occupied[inner, floor_y, inner]
    assert floor.mean() > 0.9
    assert np.all(voxels.normal[inner, floor_y, inner][floor][:, 1] > 0.999)
    assert np.abs(voxels.albedo[inner, floor_y, inner, :3][floor]
                  - materials["white"].base_color[:3]).max() <= 0.5 / 255 + 1e-6

    # The ceiling panel stands in for the spot light (Material.is_light_surface), so its voxels
    # carry no emission; a wall made emissive in place carries its radiance, and only its voxels.
    assert any(m.is_light_surface for m in scene.materials) and not voxels.emission.any()
    green = materials["green"]
    green.emissive_factor = (0.5, 1.0, 0.25)
    green.emissive_strength = 2.0
    glowing = svogi.voxelize(scene, res=32, mode="thin")
    lit = glowing.emission.max(axis=-1) > 0
    assert lit.any() and np.all(glowing.coordinates[lit[tuple(glowing.coordinates.T)]][:, 0]
                                == wall_of["green"])
    interior = glowing.emission[wall_of["green"], inner, inner][occupied[wall_of["green"], inner, inner]]
    np.testing.assert_allclose(interior, np.broadcast_to(green.emission, interior.shape), rtol=1e-3)


@needs_validation  # svogi export
def test_export_mitsuba_writes_what_svogi_export_writes(tmp_path):
    cli = tmp_path / "cli"
    result = run_cli("export", "cornell", "--mitsuba", cli, "--size", "64x64")
    assert result.returncode == 0, result.stderr
    ours = tmp_path / "python"
    written = svogi.export_mitsuba(svogi.cornell_box(), ours, size=(64, 64))
    assert written["scene_file"] == ours / "scene.xml"
    assert written["meshes"] > 0 and written["emitters"] > 0 and written["integrator"] == "path"
    files = sorted(p.relative_to(cli) for p in cli.rglob("*") if p.is_file())
    assert files == sorted(p.relative_to(ours) for p in ours.rglob("*") if p.is_file())
    for name in files:
        if name.name != "svogi_export.json":  # it names the folder it was written to
            assert (cli / name).read_bytes() == (ours / name).read_bytes(), name
    assert json.loads((ours / "svogi_export.json").read_text())["notes"] == written["notes"]


@needs_validation
def test_errors_carry_the_command_lines_text_with_keywords(tmp_path):
    expected = cli_error(run_cli("validate", BUNNY, "--res", 3))
    assert expected.startswith("--res 3")
    scene = svogi.load_scene(BUNNY)
    for call in (svogi.voxelize, svogi.validate):
        with pytest.raises(svogi.Error) as raised:
            call(scene, res=3)
        assert str(raised.value) == "res=3" + expected[len("--res 3"):]
    with pytest.raises(svogi.Error, match=r"^mode=cube: unknown mode"):
        svogi.voxelize(scene, mode="cube")
    # A grid whose arrays exceed the CPU budget fails before any work, naming the budget.
    with pytest.raises(svogi.Error, match=r"^the NumPy arrays of the 1024\^3 grid would need "
                                          r".* over the CPU memory budget of 16 MiB "
                                          r"\(cpu_memory_budget\)"):
        svogi.voxelize(scene, res=1024, cpu_memory_budget=16)
    # An output may not be an input (the fix-first rule for every command).
    with pytest.raises(svogi.Error, match=r"^folder .*meshes: holds the input file .*bunny00.off"):
        svogi.export_mitsuba(scene, BUNNY.parent)
    # The GPU budget is named and refused as the command refuses it.
    expected = cli_error(run_cli("validate", BUNNY, "--memory-budget", 0))
    with pytest.raises(svogi.Error) as raised:
        svogi.voxelize(scene, memory_budget=0)
    assert str(raised.value) == "memory_budget=0" + expected[len("--memory-budget 0"):]


def test_the_sweep_example_plots_error_falling_with_resolution(tmp_path):
    """examples/aperture_resolution_sweep.py: its error is against Mitsuba's path tracer."""
    import re
    import subprocess
    import sys

    plot = tmp_path / "sweep.png"
    result = subprocess.run([sys.executable, ROOT / "examples/aperture_resolution_sweep.py", plot],
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert plot.stat().st_size > 10000
    rows = re.findall(r"res (\d+) aperture (\d+): \d+ ms, relative MSE ([\d.]+)", result.stdout)
    assert len(rows) == 12
    error = {(int(r), int(a)): float(e) for r, a, e in rows}
    assert max(error.values()) < 0.02
    assert max(error[64, a] for a in (30, 45, 60, 90)) < min(error[16, a] for a in (30, 45, 60, 90))
