"""tools/brick_format_error.py end to end on a two-cell bench run of the Cornell box (32^3,
48x48, the octree in both brick formats): the records say their format, the compact octree is
smaller by what its pools save, its images are close to rgba16f's but not equal (the format
rounds), and a run without a second format is refused."""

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

TOOL = support.ROOT / "tools" / "brick_format_error.py"


def bench(out: Path, formats: str) -> None:
    support.run_svogi("bench", "matrix", "--scenes", "cornell", "--res", "32", "--volumes", "octree",
                      "--filtering", "isotropic", "--no-variations", "--size", "48x48", "--repeats", "1",
                      "--brick-formats", formats, "--save-images", "--out", str(out))


class BrickFormatError(unittest.TestCase):
    def test_compact_against_rgba16f(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp) / "bench"
            bench(out, "rgba16f,compact")
            base = json.loads((out / "cell_0000.json").read_text())
            compact = json.loads((out / "cell_0001.json").read_text())
            self.assertEqual(base["cell"]["brick_format"], "rgba16f")
            self.assertEqual(compact["cell"]["brick_format"], "compact")
            self.assertEqual(base["occupancy"], compact["occupancy"])  # the same octree

            p = subprocess.run([sys.executable, str(TOOL), str(out), "--max-flip", "0.02"],
                               capture_output=True, text=True, timeout=600)
            self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
            with open(out / "brick_formats.csv") as f:
                rows = list(csv.DictReader(f))
            self.assertEqual(len(rows), 1)
            row = rows[0]
            self.assertEqual((row["cell"], row["base_cell"], row["brick_format"]), ("1", "0", "compact"))
            # Isotropic: only the pool's texels shrink, 8 to 6 bytes; the rest stays.
            self.assertLess(float(row["bytes_ratio"]), 0.95)
            self.assertGreater(float(row["bytes_ratio"]), 0.75)
            for term in ("gi", "indirect"):
                self.assertGreater(float(row[term + "_flip_ldr"]), 0.0, term)
                self.assertLess(float(row[term + "_flip_ldr"]), 0.02, term)
            self.assertTrue((out / "brick_formats.png").is_file())
            self.assertIn("| cornell | 32 | isotropic | compact |", (out / "brick_formats.md").read_text())

            # A bound below the measured FLIP fails the run.
            p = subprocess.run([sys.executable, str(TOOL), str(out), "--max-flip", "0"],
                               capture_output=True, text=True, timeout=600)
            self.assertEqual(p.returncode, 1, p.stdout + p.stderr)

    def test_a_run_of_one_format_has_nothing_to_compare(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp) / "bench"
            bench(out, "rgba16f")
            p = subprocess.run([sys.executable, str(TOOL), str(out)], capture_output=True, text=True,
                               timeout=600)
            self.assertEqual(p.returncode, 2, p.stdout + p.stderr)
            self.assertIn("no octree cell of a format other than rgba16f", p.stderr)


if __name__ == "__main__":
    unittest.main()
