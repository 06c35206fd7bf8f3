#!/usr/bin/env python3
"""Checks the layering of the source tree (docs/architecture.md, "Folders and layers"): each
gpu/ folder includes only the folders below it, the two volumes never include each other, core/
and validation/ include no gpu/ header, and no library includes tools/.

Usage: check_layers.py [ROOT]. Prints FILE:LINE: the include and the rule it breaks, one per
line, and exits 1 when there is one.
"""
import re
import sys
from pathlib import Path

# The gpu/ layers from the bottom up; folders on one rank may not include each other.
GPU_LAYERS = [["platform"], ["scene"], ["voxelize"], ["volume"], ["dense", "octree"], ["frame"]]
RANK = {folder: rank for rank, folders in enumerate(GPU_LAYERS) for folder in folders}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def problem(source: Path, header: str):
    parts = source.parts
    target = header.split("/")
    if parts[0] in ("core", "validation") and target[0] in ("gpu", "tools"):
        return f"{parts[0]}/ never includes {target[0]}/"
    if parts[0] == "gpu" and target[0] == "tools":
        return "gpu/ never includes tools/"
    if parts[0] == "gpu" and target[0] == "gpu" and len(parts) > 2 and len(target) > 2:
        here, there = parts[1], target[1]
        if here not in RANK or there not in RANK:
            return f"gpu/{here if here not in RANK else there}/ is not a known layer"
        if here != there and RANK[there] >= RANK[here]:
            return (f"gpu/{here}/ may include only the layers below it "
                    f"({', '.join(f for r in GPU_LAYERS[:RANK[here]] for f in r) or 'none'})")
    return None


def main() -> int:
    root = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent
    problems, files = [], 0
    for folder in ("core", "gpu", "validation"):
        for path in sorted((root / folder).rglob("*")):
            if path.suffix not in (".hpp", ".cpp", ".h"):
                continue
            files += 1
            relative = path.relative_to(root)
            for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                match = INCLUDE.match(line)
                if match:
                    why = problem(relative, match.group(1))
                    if why:
                        problems.append(f"{relative}:{number}: #include \"{match.group(1)}\": {why}")
    for p in problems:
        print(p)
    if problems:
        print(f"check_layers: {len(problems)} includes break the layering in {files} files")
        return 1
    print(f"check_layers: {files} files keep the layering")
    return 0


if __name__ == "__main__":
    sys.exit(main())
