#!/usr/bin/env python3
"""Checks that every stage's parameters reach its shaders through a std140 uniform block
(docs/style.md, "A stage's parameters"): no shader under shaders/ (outside shaders/test/, whose
kernels the tests drive by hand) declares a loose uniform of a non-opaque type. Samplers and
images stay loose: they are bound by unit, not set. The shared headers' blocks are declared as
`layout(std140, binding = ...) uniform NameBlock { Params uName; };`.

Usage: check_uniform_blocks.py [ROOT]. Prints FILE:LINE: the declaration, one per line, and
exits 1 when there is one.
"""
import re
import sys
from pathlib import Path

# `uniform TYPE NAME` outside a block: the type is not opaque and no `{` follows.
LOOSE = re.compile(r"^\s*(?:layout\s*\([^)]*\)\s*)?uniform\s+(?:(?:highp|mediump|lowp)\s+)?"
                   r"(\w+)\s+\w+\s*(?:\[[^\]]*\])?\s*(?:=[^;]*)?;")
OPAQUE = re.compile(r"^(?:[iu]?sampler\w*|[iu]?image\w*|atomic_uint)$")


def loose_uniforms(root: Path):
    shaders = root / "shaders"
    for path in sorted(shaders.rglob("*")):
        if path.suffix not in (".glsl", ".h") or "test" in path.relative_to(shaders).parts[:1]:
            continue
        for number, line in enumerate(path.read_text().splitlines(), 1):
            code = line.split("//", 1)[0]
            match = LOOSE.match(code)
            if match and not OPAQUE.match(match.group(1)):
                yield f"{path.relative_to(root)}:{number}: {code.strip()}"


def main() -> int:
    root = Path(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent)
    problems = list(loose_uniforms(root))
    for line in problems:
        print(f"{line}  (a stage's parameters go in a uniform block: docs/style.md)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
