#!/usr/bin/env python3
"""A bench sweep split into jobs gives the records of one serial run (ctest bench.parallel_sweep).

The same four-cell matrix is run three ways: serially by one `svogi bench matrix`, as one job per
cell under GNU parallel at -j2, and one cell through bench/slurm_matrix.sh as a Slurm array task
runs it. Every record must equal the serial one but for what a run cannot repeat (the timings,
the host and its job, the octree's run-to-run spread in the image mean). Then `bench summarize`
merges records that two hosts wrote into their own folders, and refuses records of another
commit, other settings or a cell found twice, naming the file. bench/README.md, "Sweeps on many
machines".
"""
import copy
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SVOGI = os.environ.get("SVOGI_EXE", str(ROOT / "build/release/tools/svogi"))
# What numbers the cells (list-cells takes these), then how each cell is run.
MATRIX = ["--scenes", "cornell", "--res", "16,32", "--volumes", "dense,octree",
          "--filtering", "anisotropic", "--no-variations", "--size", "32x32"]
RUN = [*MATRIX, "--warmup", "0", "--repeats", "1"]


def run(args, env=None, check=True):
    result = subprocess.run(args, capture_output=True, text=True, env=env, timeout=600)
    if check and result.returncode != 0:
        raise AssertionError(f"{' '.join(map(str, args))} exited {result.returncode}:\n"
                             f"{result.stdout}\n{result.stderr}")
    return result


def records(folder):
    return {int(p.stem.split("_")[1]): json.loads(p.read_text())
            for p in sorted(Path(folder).glob("cell_*.json"))}


def summary_rows(folder):
    with open(Path(folder) / "summary.csv", newline="") as f:
        return list(csv.DictReader(f))


def repeatable(record):
    """The record without what another run of the same cell may change."""
    r = copy.deepcopy(record)
    r.pop("host")
    r.pop("image_mean_rgb")
    for key in [k for k in r if k.endswith("_ms")]:
        r.pop(key)
    # Which stages ran and how many GPU samples each gave, not their times.
    r["stages"] = {name: s["gpu_samples"] for name, s in r["stages"].items()}
    return r


class ParallelSweep(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="svogi_sweep_"))
        cls.cells = [line.split("\t")[0]
                     for line in run([SVOGI, "bench", "list-cells", *MATRIX]).stdout.splitlines()]
        cls.serial = cls.tmp / "serial"
        run([SVOGI, "bench", "matrix", *RUN, "--out", cls.serial])
        cls.parallel = cls.tmp / "parallel"
        run(["parallel", "-j2", "--halt", "now,fail=1", SVOGI, "bench", "matrix", *RUN,
             "--cell", "{}", "--out", cls.parallel, ":::", *cls.cells])

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_parallel_jobs_write_the_serial_records_but_the_timings(self):
        self.assertEqual(self.cells, ["0", "1", "2", "3"])
        serial, parallel = records(self.serial), records(self.parallel)
        self.assertEqual(sorted(serial), [0, 1, 2, 3])
        self.assertEqual(sorted(parallel), sorted(serial))
        for k in serial:
            with self.subTest(cell=k):
                self.assertEqual(repeatable(parallel[k]), repeatable(serial[k]))
                for a, b in zip(parallel[k]["image_mean_rgb"], serial[k]["image_mean_rgb"]):
                    self.assertAlmostEqual(a, b, delta=1e-4 * max(abs(b), 1e-3))
                self.assertEqual(parallel[k]["host"]["name"], os.uname().nodename)
                self.assertGreater(parallel[k]["frame_ms"]["median"], 0.0)
        # The jobs write no summary (one cell each); summarize writes the serial run's rows.
        self.assertFalse((self.parallel / "summary.csv").exists())
        run([SVOGI, "bench", "summarize", "--out", self.parallel])
        kept = ["index", "scene", "resolution", "volume", "filtering", "setting", "width",
                "height", "voxel_structure_bytes", "total_bytes", "occupied_voxels", "device",
                "commit", "host"]
        self.assertEqual([{k: r[k] for k in kept} for r in summary_rows(self.parallel)],
                         [{k: r[k] for k in kept} for r in summary_rows(self.serial)])

    def test_the_slurm_script_runs_a_cell_as_an_array_task_would(self):
        script = ROOT / "bench" / "slurm_matrix.sh"
        run(["bash", "-n", script])
        out = self.tmp / "slurm"
        env = dict(os.environ, SVOGI=SVOGI, SLURM_ARRAY_TASK_ID="2", SLURM_ARRAY_JOB_ID="4711",
                   SLURM_JOB_ID="4713")
        run(["bash", script, out, *RUN], env=env)
        record = records(out)
        self.assertEqual(sorted(record), [2])
        self.assertEqual(record[2]["host"]["job"], "4711_2")
        self.assertEqual(repeatable(record[2]), repeatable(records(self.serial)[2]))
        # Without an array task it refuses instead of running every cell.
        env.pop("SLURM_ARRAY_TASK_ID")
        refused = run(["bash", script, out, *RUN], env=env, check=False)
        self.assertEqual(refused.returncode, 2)
        self.assertIn("SLURM_ARRAY_TASK_ID", refused.stderr)

    def host_folders(self):
        """Cells 0 and 1 from host node-a, 2 and 3 from node-b, each in its own folder."""
        folders = {}
        for host, cells in (("node-a", (0, 1)), ("node-b", (2, 3))):
            folder = self.tmp / f"from_{host}"
            shutil.rmtree(folder, ignore_errors=True)
            folder.mkdir()
            for k in cells:
                record = records(self.parallel)[k]
                record["host"] = {"name": host, "job": f"99_{k}"}
                (folder / f"cell_{k:04d}.json").write_text(json.dumps(record))
            folders[host] = folder
        return folders

    def summarize(self, *folders, check=True):
        out = self.tmp / "merged"
        shutil.rmtree(out, ignore_errors=True)
        args = [SVOGI, "bench", "summarize", "--out", out]
        for f in folders:
            args += ["--from", f]
        return run(args, check=check), out

    def test_summarize_merges_the_hosts_folders(self):
        folders = self.host_folders()
        result, out = self.summarize(folders["node-a"], folders["node-b"])
        self.assertIn("4 cells from 2 folder(s)", result.stdout)
        md = (out / "summary.md").read_text()
        self.assertIn("Hosts: node-a (cells 0, 1), node-b (cells 2, 3).", md)
        hosts = [r["host"] for r in summary_rows(out)]
        self.assertEqual(hosts, ["node-a", "node-a", "node-b", "node-b"])
        # Two octree / dense pairs (16^3 and 32^3) across the hosts' folders.
        self.assertEqual(md.count("| cornell | 16 | default |") +
                         md.count("| cornell | 32 | default |"), 2)

    def test_summarize_refuses_records_of_another_sweep_naming_the_file(self):
        cases = {
            "commit": lambda r: r.update(commit="0123456789ab"),
            "repeats": lambda r: r.update(repeats=5),
            "sweep": lambda r: r["sweep"]["matrix"].update(resolutions=[16, 64]),
            "device/renderer": lambda r: r["device"].update(renderer="NVIDIA H100"),
        }
        for what, change in cases.items():
            with self.subTest(field=what):
                folders = self.host_folders()
                path = folders["node-b"] / "cell_0003.json"
                record = json.loads(path.read_text())
                change(record)
                path.write_text(json.dumps(record))
                result, out = self.summarize(folders["node-a"], folders["node-b"], check=False)
                self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
                self.assertIn(str(path), result.stderr)
                self.assertIn(f"({what} ", result.stderr)
                self.assertFalse((out / "summary.md").exists())

    def test_summarize_refuses_a_cell_found_twice(self):
        folders = self.host_folders()
        twice = self.tmp / "again"
        shutil.rmtree(twice, ignore_errors=True)
        shutil.copytree(folders["node-a"], twice)
        result, _ = self.summarize(folders["node-a"], twice, check=False)
        self.assertEqual(result.returncode, 1)
        self.assertIn("cell 0 is in both", result.stderr)


if __name__ == "__main__":
    sys.exit(unittest.main())
