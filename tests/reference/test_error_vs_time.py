"""tools/error_vs_time.py end to end on a two-cell bench run of the Cornell box (32^3, 48x48,
a 64-spp reference): the records carry their images, the exported scene is the one the cells
rendered, and the table holds both cells with metrics that say what they should (the octree
and the dense isotropic volume are one method, so they score alike; the direct term, with
little to do with the voxels, is close to the reference's)."""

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


class ErrorVsTime(unittest.TestCase):
    def test_two_cells_against_the_reference(self):
        with tempfile.TemporaryDirectory() as tmp:
            bench = Path(tmp) / "bench"
            support.run_svogi("bench", "matrix", "--scenes", "cornell", "--res", "32", "--volumes", "dense", "octree",
                              "--filtering", "isotropic", "--no-variations", "--size", "48x48",
                              "--repeats", "1", "--save-images", "--out", str(bench))
            record = json.loads((bench / "cell_0000.json").read_text())
            self.assertEqual(set(record["images"]), {"gi", "direct", "indirect"})
            for name in record["images"].values():
                self.assertTrue((bench / name).is_file(), name)
            meta = json.loads((bench / "mitsuba" / "cornell" / "svogi_export.json").read_text())
            self.assertEqual((meta["width"], meta["height"]), (48, 48))

            p = subprocess.run([sys.executable, str(support.ROOT / "tools" / "error_vs_time.py"), str(bench),
                                "--spp", "cornell=64", "--cache", str(Path(tmp) / "cache")],
                               capture_output=True, text=True, timeout=600)
            self.assertEqual(p.returncode, 0, p.stderr)
            with open(bench / "error" / "error.csv") as f:
                rows = list(csv.DictReader(f))
            self.assertEqual([r["volume"] for r in rows], ["dense", "octree"])
            dense, octree = rows
            self.assertLess(abs(float(dense["gi_flip_ldr"]) - float(octree["gi_flip_ldr"])), 0.03)
            for r in rows:
                self.assertAlmostEqual(float(r["direct_mean_ratio"]), 1.0, delta=0.15)
                self.assertGreater(float(r["gi_ssim"]), 0.3)
            self.assertIn("True", [r["pareto"] for r in rows])
            self.assertTrue((bench / "error" / "error_vs_time_cornell.png").is_file())
            self.assertTrue((bench / "error" / "comparison_cornell.png").is_file())
            self.assertIn("## cornell", (bench / "error" / "error.md").read_text())


if __name__ == "__main__":
    unittest.main()
