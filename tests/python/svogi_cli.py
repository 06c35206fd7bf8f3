"""The svogi program of the same build (SVOGI_EXE, set by ctest), which the module's tests hold
the module to: its outputs, and the one line it prints for an error."""
import os
import pathlib
import subprocess

SVOGI_EXE = os.environ["SVOGI_EXE"]
ROOT = pathlib.Path(__file__).resolve().parents[2]


def run_cli(*args):
    return subprocess.run([SVOGI_EXE, *map(str, args)], capture_output=True, text=True)


def cli_error(result):
    """The text after 'svogi: error: ' of a run that failed with status 1."""
    assert result.returncode == 1, result.stdout + result.stderr
    lines = [l for l in result.stderr.splitlines() if l.startswith("svogi: error: ")]
    assert len(lines) == 1, result.stderr
    return lines[0][len("svogi: error: "):]
