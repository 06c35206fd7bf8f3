#!/usr/bin/env python3
"""The whole svogi command under mutation (docs/fuzzing.md, `scripts/fuzz.sh cli`).

    fuzz_cli.py run [--count N] [--workers 2] [--random-seed S] [--max-seconds T] [--svogi PATH]
    fuzz_cli.py replay DIR [--svogi PATH]

`run` mutates the seeds of every format (tests/fuzz/seeds: OBJ, OFF, PLY, glTF, GLB, an OBJ with
its MTL and PNG texture) and sends each mutated input through `svogi render` with both volumes
and `svogi validate`, at small sizes, each under a 4 GiB address-space limit and a 30 s wall-clock
limit. A finding is a signal, an out-of-memory end, a hang, an exit status other than 0, 1 or 2,
or an end whose stderr is not one plain `svogi: error: ...` line (svogi's one-line warnings and
progress, `svogi: warning: ...` or spdlog's `[time] [svogi] [warning] ...`, are allowed). Each new kind of finding is kept in build/fuzz/findings/cli/<name>/ (the input
files and command.json); a fixed one is copied to tests/fuzz/regressions/cli/, where `replay`
(the ctest fuzz.cli_regressions) runs it again and fails when it is still a finding. A kept
regression whose cause is not fixed yet carries "open": "<who, what>" in its command.json: it is
reported, not failed, until it is fixed.
"""

import argparse
import concurrent.futures
import json
import os
import random
import re
import resource
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SEEDS = ROOT / "tests" / "fuzz" / "seeds"
ADDRESS_SPACE_LIMIT = 4 << 30
TIME_LIMIT_S = 30
OPEN_TIME_LIMIT_S = 10

# The commands every input goes through; {scene} is the input, {out} a file in its folder.
COMMANDS = {
    "render-octree": ["render", "{scene}", "--volume", "octree", "--res", "16", "--size", "16x16",
                      "--out", "{out}.png"],
    "render-dense": ["render", "{scene}", "--volume", "dense", "--res", "16", "--size", "16x16",
                     "--out", "{out}.png"],
    "validate": ["validate", "{scene}", "--res", "32", "--quiet"],
}

# Library text that must not reach the user (issue 24, item 4).
LIBRARY_TEXT = re.compile(r"\[json\.exception|std::|filesystem error|basic_string|vector::|"
                          r"GL_[A-Z_]{4,}|tinygltf|nlohmann|what\(\)")
# svogi's own one-line warnings and progress (plain, or in spdlog's pattern naming svogi).
LOG_LINE = re.compile(rb"svogi: (warning|info|note): |\[[^\]]*\] \[svogi\] \[(warning|info|debug)\] ")
OUT_OF_MEMORY = re.compile(r"bad_alloc|out of memory|Cannot allocate memory|"
                           r"AddressSanitizer: (allocator|requested allocation|out of memory)")


# ---------------------------------------------------------------------------------------------
# Seeds: a case is {file name: bytes}, the first file being the scene given to the command.

def seed_cases():
    cases = []
    for fmt in ("obj", "off", "ply", "gltf", "glb"):
        for path in sorted((SEEDS / fmt).iterdir()):
            cases.append((fmt, {"scene." + fmt: path.read_bytes()}))
    # An OBJ with its material library and texture: mutations land in any of the three files.
    mtl = (SEEDS / "mtl" / "materials.mtl").read_bytes()
    mtl = mtl.replace(b"missing.png", b"texture.png").replace(b"missing_alpha.png",
                                                                b"texture.png")
    obj = (b"mtllib scene.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
           b"vt 1 1\nusemtl textured\nf 1/1 2/2 3/3\nusemtl light\nf 2/2 4/4 3/3\n")
    png = (SEEDS / "png" / "rgba_2x2.png").read_bytes()
    cases.append(("mtl", {"scene.obj": obj, "scene.mtl": mtl, "texture.png": png}))
    return cases


# ---------------------------------------------------------------------------------------------
# Mutations, each bytes -> bytes (rng first).

EXTREMES = [b"1e30", b"-1e30", b"1e-40", b"-1e-40", b"nan", b"-nan", b"inf", b"-inf", b"4.3e9",
            b"4294967296", b"18446744073709551616", b"-2147483649", b"1e308", b"1e309", b"0",
            b"-0", b"99999999999999999999999999", b"2147483647", b"65535", b"1e-320"]
NUMBER = re.compile(rb"-?\d+(\.\d*)?([eE][-+]?\d+)?")


def m_extreme_number(rng, data):
    spans = [m.span() for m in NUMBER.finditer(data)]
    if not spans:
        return data
    for _ in range(rng.choice([1, 1, 2, 5])):
        a, b = rng.choice(spans)
        data = data[:a] + rng.choice(EXTREMES) + data[b:]
        spans = [m.span() for m in NUMBER.finditer(data)]
        if not spans:
            break
    return data


def m_repeat_line(rng, data):
    lines = data.split(b"\n")
    i = rng.randrange(len(lines))
    times = rng.choice([2, 10, 100, 1000, 5000])
    return b"\n".join(lines[:i] + [lines[i]] * times + lines[i:])


def m_repeat_chunk(rng, data):
    if not data:
        return data
    a = rng.randrange(len(data))
    b = min(len(data), a + rng.randint(1, 256))
    times = rng.choice([2, 10, 100, 1000])
    return data[:a] + data[a:b] * times + data[b:]


def m_truncate(rng, data):
    return data[:rng.randrange(len(data) + 1)]


def m_byte_flip(rng, data):
    data = bytearray(data)
    for _ in range(rng.choice([1, 2, 4, 16])):
        if not data:
            break
        i = rng.randrange(len(data))
        data[i] = rng.choice([data[i] ^ (1 << rng.randrange(8)), rng.randrange(256), 0, 0xFF])
    return bytes(data)


def m_insert_bytes(rng, data):
    i = rng.randrange(len(data) + 1)
    junk = bytes(rng.randrange(256) for _ in range(rng.randint(1, 32)))
    return data[:i] + junk + data[i:]


def m_degenerate_faces(rng, data):
    # Faces that repeat an index or are collinear: OBJ and OFF wording, appended or replacing.
    if data.lstrip().startswith(b"OFF") or b"OFF" in data[:8]:
        return data + b"\n3 0 0 1\n3 1 1 1\n" * rng.choice([1, 10, 1000])
    face = rng.choice([b"f 1 1 2", b"f 1 2 1", b"f 2 2 2", b"f 1 1 1", b"f -1 -1 -2"])
    return data + b"\n" + (face + b"\n") * rng.choice([1, 10, 1000, 20000])


def m_deep_json(rng, data):
    depth = rng.choice([50, 999, 1000, 1001, 10000, 100000])
    brackets = rng.choice([(b"[", b"]"), (b'{"a":', b"}")])
    value = brackets[0] * depth + (b"0" if brackets[0] == b'{"a":' else b"") + brackets[1] * depth
    i = data.find(b"{")
    if i < 0:
        return data
    return data[:i + 1] + b'"extras":' + value + b"," + data[i + 1:]


GENERIC = [m_extreme_number, m_repeat_line, m_repeat_chunk, m_truncate, m_byte_flip,
           m_insert_bytes]
BY_FORMAT = {
    "obj": GENERIC + [m_degenerate_faces] * 2,
    "off": GENERIC + [m_degenerate_faces] * 2,
    "ply": GENERIC,
    "gltf": GENERIC + [m_deep_json] * 2,
    "glb": GENERIC + [m_deep_json] * 2,
    "mtl": GENERIC,
}


def glb_split(data):
    """(JSON chunk, the bytes after it) of a GLB, or None."""
    if len(data) < 20 or data[:4] != b"glTF":
        return None
    json_len = struct.unpack_from("<I", data, 12)[0]
    json_chunk = data[20:20 + json_len]
    return json_chunk, data[20 + json_len:]


def glb_join(json_chunk, tail):
    json_chunk += b" " * (-len(json_chunk) % 4)
    body = struct.pack("<II", len(json_chunk), 0x4E4F534A) + json_chunk + tail
    return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body


def mutate(rng, fmt, files):
    files = dict(files)
    names = list(files)
    applied = []
    for _ in range(rng.choice([1, 1, 2, 3])):
        name = rng.choice(names) if fmt == "mtl" else names[0]
        mutation = rng.choice(BY_FORMAT[fmt])
        data = files[name]
        if fmt == "glb" and mutation in (m_deep_json, m_extreme_number, m_repeat_line) and \
                glb_split(data):
            # Mutate the JSON chunk and keep the container consistent, so that the JSON parser
            # (not only the container check) sees the mutation.
            json_chunk, tail = glb_split(data)
            data = glb_join(mutation(rng, json_chunk), tail)
        else:
            data = mutation(rng, data)
        files[name] = data
        applied.append(f"{mutation.__name__[2:]}({name})")
    return files, applied


# ---------------------------------------------------------------------------------------------
# Running one command and judging its end.

def limit_child():
    resource.setrlimit(resource.RLIMIT_AS, (ADDRESS_SPACE_LIMIT, ADDRESS_SPACE_LIMIT))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def no_core_child():
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


_asan_builds = {}


def built_with_asan(svogi):
    """True for a svogi linked with AddressSanitizer (the debug preset, as ctest runs it)."""
    if svogi not in _asan_builds:
        with open(svogi, "rb") as f:
            _asan_builds[svogi] = b"libasan.so" in f.read()
    return _asan_builds[svogi]


def run_command(svogi, folder, args, time_limit=TIME_LIMIT_S):
    """(rc or None on time-out, stderr text, seconds)."""
    start = time.monotonic()
    env, limit = None, limit_child
    if built_with_asan(svogi):
        # ASan reserves terabytes of shadow address space at start, which RLIMIT_AS refuses
        # (it aborts before main): its own limits bound the resident set and each allocation.
        mib = ADDRESS_SPACE_LIMIT >> 20
        env = dict(os.environ)
        env["ASAN_OPTIONS"] = ":".join(
            filter(None, [env.get("ASAN_OPTIONS"), f"hard_rss_limit_mb={mib}",
                          f"malloc_limit_mb={mib}"]))
        limit = no_core_child
    proc = subprocess.Popen([svogi] + args, cwd=folder, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, preexec_fn=limit, env=env,
                            start_new_session=True)
    try:
        _, err = proc.communicate(timeout=time_limit)
        rc = proc.returncode
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        _, err = proc.communicate()
        rc = None
    return rc, err, time.monotonic() - start


def printable(line):
    try:
        text = line.decode("utf-8")
    except UnicodeDecodeError:
        return False
    return not any(ord(c) < 0x20 or ord(c) == 0x7F for c in text)


def judge(rc, err, time_limit=TIME_LIMIT_S):
    """None when the end is acceptable, else (kind, detail)."""
    text = err.decode("utf-8", "replace")
    if rc is None:
        return "hang", f"no end in {time_limit:g} s"
    if rc < 0:
        return "signal", signal.Signals(-rc).name
    if OUT_OF_MEMORY.search(text):
        return "out-of-memory", text.strip().splitlines()[-1][:200]
    if rc not in (0, 1, 2):
        return "exit-code", f"exit {rc}"
    lines = [line for line in err.split(b"\n") if line.strip()]
    others = [line for line in lines if not LOG_LINE.match(line)]
    if rc == 0:
        if others:
            return "stray-stderr", others[0].decode("utf-8", "replace")[:200]
        return None
    if len(others) != 1 or not others[0].startswith(b"svogi: error: "):
        first = others[0].decode("utf-8", "replace")[:200] if others else "(nothing)"
        return "not-one-line", f"{len(others)} lines: {first}"
    line = others[0]
    if not printable(line):
        return "unprintable", repr(line[:200])
    if len(line) > 1000:
        return "too-long", f"{len(line)} bytes"
    if LIBRARY_TEXT.search(line.decode("utf-8")):
        return "library-text", line.decode("utf-8")[:200]
    return None


def signature(command, finding, fmt):
    """What makes two findings the same: command, kind and the message without numbers."""
    kind, detail = finding
    words = re.sub(r"[0-9.e+-]+", "#", detail)
    words = re.sub(r"\S*scene\.\w+", "FILE", words)[:80]
    return f"{command}|{kind}|{fmt}|{words}" if kind in ("library-text", "not-one-line",
                                                         "stray-stderr", "unprintable") \
        else f"{command}|{kind}|{fmt}"


def run_case(svogi, case_id, fmt, files, applied, commands, keep_dir):
    """Writes the case to a fresh folder, runs each command; returns its results."""
    results = []
    with tempfile.TemporaryDirectory(prefix="svogi-fuzz-cli-") as tmp:
        folder = Path(tmp)
        for name, data in files.items():
            (folder / name).write_bytes(data)
        scene = next(iter(files))
        for command in commands:
            args = [a.format(scene=scene, out="out") for a in COMMANDS[command]]
            rc, err, seconds = run_command(svogi, folder, args)
            finding = judge(rc, err)
            results.append({"case": case_id, "format": fmt, "command": command, "rc": rc,
                            "seconds": seconds, "finding": finding, "mutations": applied,
                            "stderr": err.decode("utf-8", "replace")[-2000:]})
    return results


def keep_finding(keep_dir, name, fmt, files, result):
    folder = keep_dir / name
    folder.mkdir(parents=True, exist_ok=True)
    for file_name, data in files.items():
        (folder / file_name).write_bytes(data)
    scene = next(iter(files))
    record = {"scene": scene, "args": COMMANDS[result["command"]], "format": fmt,
              "mutations": result["mutations"],
              "symptom": f"{result['finding'][0]}: {result['finding'][1]}",
              "stderr_tail": result["stderr"][-600:]}
    (folder / "command.json").write_text(json.dumps(record, indent=1) + "\n")


# ---------------------------------------------------------------------------------------------

def snapshot(svogi):
    """A copy of svogi, of the build's own libraries it loads (with the image-codec module
    that libsvogi_core opens beside itself) and of the shaders, in a folder of its own: a long
    run must not see a rebuild or a shader edit (by anyone working in the tree) half-way."""
    folder = Path(tempfile.mkdtemp(prefix="svogi-fuzz-cli-bin-"))
    shutil.copy2(svogi, folder / "svogi")
    ldd = subprocess.run(["ldd", svogi], capture_output=True, text=True, check=True).stdout
    for library in re.findall(r"=> (\S+)", ldd):
        if Path(library).resolve().is_relative_to(ROOT):
            shutil.copy2(library, folder / Path(library).name)
            for module in Path(library).resolve().parent.glob("libsvogi_image_codecs.so"):
                shutil.copy2(module, folder / module.name)
    shutil.copytree(os.environ.get("SVOGI_SHADER_DIR") or ROOT / "shaders", folder / "shaders")
    os.environ["SVOGI_SHADER_DIR"] = str(folder / "shaders")
    os.environ["LD_LIBRARY_PATH"] = str(folder) + (
        ":" + os.environ["LD_LIBRARY_PATH"] if os.environ.get("LD_LIBRARY_PATH") else "")
    return folder


def cmd_run(options):
    rng = random.Random(options.random_seed)
    bin_dir = snapshot(options.svogi)
    options.svogi = str(bin_dir / "svogi")
    cases = seed_cases()
    keep_dir = Path(options.findings)
    keep_dir.mkdir(parents=True, exist_ok=True)
    commands = list(COMMANDS)
    print(f"svogi fuzz cli: {options.count} mutated inputs x {len(commands)} commands "
          f"({', '.join(commands)}), {options.workers} workers, random seed "
          f"{options.random_seed}, limits {ADDRESS_SPACE_LIMIT >> 30} GiB and {TIME_LIMIT_S} s",
          flush=True)
    jobs = []
    for i in range(options.count):
        fmt, files = rng.choice(cases)
        files, applied = mutate(rng, fmt, files)
        jobs.append((i, fmt, files, applied))
    seen = {}
    per_format = {}
    per_command = {c: [0, 0, 0.0, 0] for c in commands}  # runs, findings, seconds, exit 0
    kinds = {}
    start = time.monotonic()
    done = 0
    findings = 0
    with concurrent.futures.ThreadPoolExecutor(options.workers) as pool:
        futures = {pool.submit(run_case, options.svogi, i, fmt, files, applied, commands,
                               keep_dir): (i, fmt, files) for i, fmt, files, applied in jobs}
        for future in concurrent.futures.as_completed(futures):
            i, fmt, files = futures[future]
            stats = per_format.setdefault(fmt, [0, 0])
            stats[0] += 1
            for result in future.result():
                if result["rc"] in (126, 127):
                    # The shell's "cannot execute" and "not found": svogi itself did not start.
                    print(f"svogi fuzz cli: svogi did not start (exit {result['rc']}): "
                          f"{result['stderr'].strip()[:300]}", file=sys.stderr)
                    pool.shutdown(wait=False, cancel_futures=True)
                    return 2
                per_command[result["command"]][0] += 1
                per_command[result["command"]][2] += result["seconds"]
                per_command[result["command"]][3] += result["rc"] == 0
                if result["finding"] is None:
                    continue
                findings += 1
                stats[1] += 1
                per_command[result["command"]][1] += 1
                kind = result["finding"][0]
                kinds[kind] = kinds.get(kind, 0) + 1
                sig = signature(result["command"], result["finding"], fmt)
                if sig not in seen:
                    name = f"{len(seen):03d}_{fmt}_{result['command']}_{kind}"
                    seen[sig] = name
                    keep_finding(keep_dir, name, fmt, files, result)
                    print(f"  NEW FINDING {name}: {result['finding'][1]} "
                          f"[{', '.join(result['mutations'])}]", flush=True)
            done += 1
            if options.max_seconds and time.monotonic() - start > options.max_seconds:
                print(f"  stopping at the time limit ({options.max_seconds} s): {done} of "
                      f"{len(jobs)} inputs ran", flush=True)
                for pending in futures:
                    pending.cancel()
                break
            if done % 25 == 0 or done == len(jobs):
                elapsed = time.monotonic() - start
                print(f"  {done}/{len(jobs)} inputs, {findings} findings ({len(seen)} kinds), "
                      f"{done / elapsed:.2f} inputs/s, {elapsed:.0f} s", flush=True)
    elapsed = time.monotonic() - start
    print()
    print("| format | inputs | findings |")
    print("|---|---|---|")
    for fmt, (n, f) in sorted(per_format.items()):
        print(f"| {fmt} | {n} | {f} |")
    print()
    # How many inputs got past the loaders (exit 0) tells how deep the mutations reach.
    print("| command | runs | exit 0 | findings | mean seconds |")
    print("|---|---|---|---|---|")
    for c, (n, f, s, ok) in per_command.items():
        print(f"| {c} | {n} | {ok} | {f} | {s / max(n, 1):.2f} |")
    print()
    print(f"{done} inputs, {sum(v[0] for v in per_command.values())} command runs in "
          f"{elapsed:.0f} s ({done / max(elapsed, 1e-9):.2f} inputs/s); {findings} findings "
          f"of {len(seen)} kinds{': ' + ', '.join(f'{k} {v}' for k, v in kinds.items()) if kinds else ''}"
          f"{'; kept in ' + str(keep_dir) if seen else ''}")
    shutil.rmtree(bin_dir, ignore_errors=True)
    return 1 if findings else 0


def cmd_replay(options):
    folders = sorted(p.parent for p in Path(options.dir).glob("*/command.json"))
    failed = 0
    for folder in folders:
        record = json.loads((folder / "command.json").read_text())
        with tempfile.TemporaryDirectory(prefix="svogi-fuzz-replay-") as tmp:
            for f in folder.iterdir():
                if f.name != "command.json":
                    shutil.copy(f, tmp)
            args = [a.format(scene=record["scene"], out="out") for a in record["args"]]
            is_open = record.get("open")
            # A known open hang needs no 30 s to show it is still there.
            limit = OPEN_TIME_LIMIT_S if is_open else TIME_LIMIT_S
            rc, err, seconds = run_command(options.svogi, tmp, args, limit)
        finding = judge(rc, err, limit)
        if finding is None:
            state = "fixed" + (" (still marked open: remove the mark)" if is_open else "")
        elif is_open:
            state = f"OPEN, known ({is_open}): {finding[0]}: {finding[1]}"
        else:
            state = f"FINDING AGAIN: {finding[0]}: {finding[1]}"
            failed += 1
        print(f"{folder.name}: svogi {' '.join(args)}: {state} ({seconds:.1f} s)", flush=True)
    print(f"{len(folders)} regressions, {failed} findings again")
    return 1 if failed or not folders else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--svogi", default=str(ROOT / "build" / "release" / "tools" / "svogi"))
    sub = parser.add_subparsers(dest="mode", required=True)
    run = sub.add_parser("run")
    run.add_argument("--count", type=int, default=300)
    run.add_argument("--workers", type=int, default=2)
    run.add_argument("--random-seed", type=int, default=1)
    run.add_argument("--max-seconds", type=float, default=0,
                     help="stop after this long (the inputs under way finish), 0: no limit")
    run.add_argument("--findings", default=str(ROOT / "build" / "fuzz" / "findings" / "cli"))
    replay = sub.add_parser("replay")
    replay.add_argument("dir")
    options = parser.parse_args()
    if not os.access(options.svogi, os.X_OK):
        print(f"svogi fuzz cli: {options.svogi} is not an executable (build the release "
              "preset's svogi target)", file=sys.stderr)
        return 2
    return cmd_run(options) if options.mode == "run" else cmd_replay(options)


if __name__ == "__main__":
    sys.exit(main())
