#!/usr/bin/env python3
"""Checks that every stage's parameters reach its shaders through a std140 uniform block
(docs/style.md, "A stage's parameters"): no shader file under shaders/ (outside shaders/test/,
whose kernels the tests drive by hand) declares a loose uniform of a non-opaque type, and every
uniform block is std140 (`layout(std140, binding = ...) uniform NameBlock { Params uName; };`,
as the shared headers declare them). Samplers and images stay loose: they are bound by unit,
not set. Comments are skipped; declarations in an inactive #if branch count too.

Usage: check_uniform_blocks.py [ROOT]. Prints FILE:LINE: the declaration, one per line, and
exits 1 when there is one.
"""
import re
import sys
from pathlib import Path

COMMENT = re.compile(r"/\*.*?\*/|//[^\n]*", re.S)
UNIFORM = re.compile(r"\buniform\b")
OPAQUE = re.compile(r"^(?:[iu]?sampler\w*|[iu]?image\w*|atomic_uint)$")
QUALIFIERS = {"highp", "mediump", "lowp", "precise", "invariant", "coherent", "volatile",
              "restrict", "readonly", "writeonly", "flat", "smooth", "noperspective"}


def without_comments(text: str) -> str:
    # Comments become blanks of the same line count, so that line numbers stay.
    text = COMMENT.sub(lambda m: "\n" * m.group(0).count("\n"), text)
    # Preprocessor lines (a #define may mention the word) are no declarations.
    return "\n".join("" if line.lstrip().startswith("#") else line for line in text.split("\n"))


def problems_in(text: str):
    """(line, what) for each loose non-opaque uniform and each block that is not std140."""
    code = without_comments(text)
    for match in UNIFORM.finditer(code):
        start = max(code.rfind(c, 0, match.start()) for c in ";{}") + 1
        ends = [i for i in (code.find(";", match.end()), code.find("{", match.end())) if i >= 0]
        end = min(ends) if ends else len(code)
        line = code.count("\n", 0, match.start()) + 1
        statement = " ".join(code[start:end + 1].split())
        if end < len(code) and code[end] == "{":
            if not re.search(r"\bstd140\b", code[start:match.start()]):
                yield line, f"{statement} ... (a uniform block is std140)"
            continue
        words = [w for w in re.split(r"[\s,\[\]]+", code[match.end():end]) if w]
        words = [w for w in words if w not in QUALIFIERS]
        if words and words[0] != "subroutine" and not OPAQUE.match(words[0]):
            yield line, f"{statement} (a stage's parameters go in a uniform block)"
        elif code[start:match.start()].split()[-1:] == ["subroutine"]:
            yield line, f"{statement} (a stage's parameters go in a uniform block)"


def loose_uniforms(root: Path):
    shaders = root / "shaders"
    for path in sorted(p for p in shaders.rglob("*") if p.is_file()):
        if path.relative_to(shaders).parts[0] == "test":
            continue
        for line, what in problems_in(path.read_text()):
            yield f"{path.relative_to(root)}:{line}: {what}"


def main() -> int:
    root = Path(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent)
    problems = list(loose_uniforms(root))
    for line in problems:
        print(f"{line}  (docs/style.md)")
    if not problems:
        print(f"check_uniform_blocks: no loose uniform in {root / 'shaders'}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
