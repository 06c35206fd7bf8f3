#!/usr/bin/env python3
"""scripts/fuzz_cli.py's own rules: what it calls a finding, and that `replay` fails on a kept
regression that is a finding again (a stand-in svogi that crashes or prints library text)."""

import json
import os
import signal
import stat
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))
import fuzz_cli  # noqa: E402


class Judge(unittest.TestCase):
    def kind(self, rc, err):
        finding = fuzz_cli.judge(rc, err)
        return finding[0] if finding else None

    def test_acceptable_ends(self):
        self.assertIsNone(self.kind(0, b""))
        self.assertIsNone(self.kind(0, b"svogi: warning: a.obj: 3 degenerate faces\n"))
        self.assertIsNone(self.kind(1, b"svogi: error: a.obj:3: malformed number 'x'\n"))
        self.assertIsNone(self.kind(2, b"svogi: warning: w\nsvogi: error: --res: not a number\n"))
        self.assertIsNone(self.kind(0, b"[2026-12-23 15:43:51.260] [svogi] [info] a: voxelize\n"))

    def test_findings(self):
        self.assertEqual(self.kind(None, b""), "hang")
        self.assertEqual(self.kind(-signal.SIGSEGV, b""), "signal")
        self.assertEqual(self.kind(1, b"svogi: error: std::bad_alloc\n"), "out-of-memory")
        self.assertEqual(self.kind(105, b"svogi: error: x\n"), "exit-code")
        self.assertEqual(self.kind(1, b"Run with --help\nsvogi: error: x\n"), "not-one-line")
        self.assertEqual(self.kind(1, b"svogi: error: a\nsvogi: error: b\n"), "not-one-line")
        self.assertEqual(self.kind(1, b""), "not-one-line")
        self.assertEqual(self.kind(0, b"terminate called\n"), "stray-stderr")
        self.assertEqual(self.kind(0, b"[2026-12-23] [error] x\n"), "stray-stderr")
        self.assertEqual(self.kind(1, b"svogi: error: a.off:1: header '\x89PNG\x1a'\n"),
                         "unprintable")
        self.assertEqual(
            self.kind(1, b"svogi: error: a.gltf: [json.exception.parse_error.101] parse error\n"),
            "library-text")


class Replay(unittest.TestCase):
    def replay(self, script):
        with tempfile.TemporaryDirectory() as tmp:
            tmp = Path(tmp)
            fake = tmp / "svogi"
            fake.write_text("#!/bin/sh\n" + script + "\n")
            fake.chmod(fake.stat().st_mode | stat.S_IEXEC)
            case = tmp / "regressions" / "case"
            case.mkdir(parents=True)
            (case / "scene.obj").write_text("v 0 0 0\n")
            (case / "command.json").write_text(json.dumps(
                {"scene": "scene.obj", "args": ["validate", "{scene}", "--res", "32"]}))
            return subprocess.run([sys.executable, str(ROOT / "scripts" / "fuzz_cli.py"),
                                   "--svogi", str(fake), "replay", str(tmp / "regressions")],
                                  capture_output=True, text=True)

    def test_fixed_regression_passes(self):
        result = self.replay("echo 'svogi: error: scene.obj: no faces' >&2; exit 1")
        self.assertEqual(result.returncode, 0, result.stdout)

    def test_crash_again_fails(self):
        result = self.replay("kill -SEGV $$")
        self.assertEqual(result.returncode, 1, result.stdout)
        self.assertIn("FINDING AGAIN: signal: SIGSEGV", result.stdout)


if __name__ == "__main__":
    unittest.main()
