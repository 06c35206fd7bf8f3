"""svogi bench scale and tools/scale_curve.py end to end on the Cornell box at 16^3, 32^3 and
4096^3 (32x32): both volumes run at the small grids and are refused at 4096^3 with their reasons
kept; the dense bytes computed equal what the dense volume allocated where it ran; the curve's
table, CSV and plot come out, with the image error joined from an error.csv; a folder without
scale.json is refused."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import test_mitsuba_export as support  # noqa: E402

TOOL = support.ROOT / "tools" / "scale_curve.py"


def tool(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(TOOL), *args], capture_output=True, text=True,
                          timeout=300)


class ScaleCurve(unittest.TestCase):
    def test_sweep_keeps_refusals_and_draws_the_curve(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp) / "scale"
            log = support.run_svogi("bench", "scale", "--scene", "cornell", "--res", "16,32,4096",
                                    "--size", "32x32", "--warmup", "0", "--repeats", "1",
                                    "--out", str(out))
            self.assertIn("6 cells: 4 ran, 2 refused", log)
            index = json.loads((out / "scale.json").read_text())
            self.assertEqual(index["schema"], "svogi-bench-scale/1")
            self.assertEqual([p["resolution"] for p in index["points"]], [16, 32, 4096])
            for point in index["points"]:
                cells = {c["volume"]: c for c in point["cells"]}
                self.assertEqual(set(cells), {"dense", "octree"})
                if point["resolution"] == 4096:
                    self.assertEqual(cells["octree"]["status"], "refused")
                    self.assertIn("2048 voxels per side", cells["octree"]["reason"])
                    self.assertEqual(cells["dense"]["status"], "refused")
                    # Past this device's 3D textures (llvmpipe: 2048), else past the budget.
                    self.assertRegex(cells["dense"]["reason"], "3D texture limit|memory budget")
                    continue
                # Computed, never allocated, yet equal to what the dense volume allocated.
                dense = json.loads((out / cells["dense"]["record"]).read_text())
                self.assertEqual(point["dense_bytes_computed"]["anisotropic"],
                                 dense["memory_bytes"]["dense_volume"])
                self.assertLess(point["dense_bytes_computed"]["isotropic"],
                                point["dense_bytes_computed"]["anisotropic"])

            # The image error, when tools/error_vs_time.py has compared the run, is joined by cell.
            octree16 = next(c for c in index["points"][0]["cells"] if c["volume"] == "octree")
            (out / "error").mkdir()
            with open(out / "error" / "error.csv", "w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=["index", "gi_flip_ldr", "indirect_flip_ldr"])
                w.writeheader()
                w.writerow({"index": octree16["index"], "gi_flip_ldr": 0.125,
                            "indirect_flip_ldr": 0.25})
            p = tool(str(out))
            self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
            with open(out / "scale.csv", newline="") as f:
                rows = {int(r["resolution"]): r for r in csv.DictReader(f)}
            self.assertEqual(sorted(rows), [16, 32, 4096])
            for n in (16, 32):
                octree = json.loads((out / next(
                    c["record"] for p in index["points"] if p["resolution"] == n
                    for c in p["cells"] if c["volume"] == "octree")).read_text())
                self.assertEqual(int(rows[n]["octree_bytes"]), octree["voxel_structure_bytes"])
                self.assertAlmostEqual(float(rows[n]["octree_over_dense"]),
                                       octree["voxel_structure_bytes"]
                                       / int(rows[n]["dense_bytes_computed"]))
            self.assertEqual(float(rows[16]["octree_gi_flip"]), 0.125)
            self.assertEqual(float(rows[16]["octree_indirect_flip"]), 0.25)
            self.assertEqual(rows[32]["octree_gi_flip"], "")
            self.assertEqual(rows[4096]["octree_bytes"], "")
            self.assertIn("2048 voxels per side", rows[4096]["octree_refused"])
            md = (out / "scale.md").read_text()
            self.assertIn("- 4096^3, octree: --res 4096: the octree holds at most 2048", md)
            self.assertTrue((out / "scale.png").stat().st_size > 10000)

    def test_a_folder_without_scale_json_is_refused(self):
        with tempfile.TemporaryDirectory() as tmp:
            p = tool(tmp)
            self.assertEqual(p.returncode, 2)
            self.assertIn("scale.json does not exist", p.stderr)


if __name__ == "__main__":
    unittest.main()
