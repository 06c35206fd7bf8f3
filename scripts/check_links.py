#!/usr/bin/env python3
"""Checks every relative link in the project's markdown: the file it names exists, and an
anchor (#part) names a heading of that file as GitHub spells it.

Usage: check_links.py [ROOT]   (default: the repository holding this script)

Reads README.md, CHANGES.md, docs/**/*.md and bench/**/*.md (other folders' markdown too, but
not build/, out/, data/, .venv/ or hidden folders). Links to the web (http:, https:, mailto:)
are not fetched: CI has no network. Prints one line per broken link, FILE:LINE: TARGET: why,
and exits 1 when there is one; 0 and a count otherwise.
"""
import re
import sys
import unicodedata
from pathlib import Path

SKIPPED_DIRS = {"build", "out", "data", ".venv", "node_modules"}
# [text](target) and ![alt](target); the target ends at whitespace (a title may follow) or ')'.
INLINE_LINK = re.compile(r"!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
HTML_LINK = re.compile(r"""(?:href|src)\s*=\s*["']([^"']+)["']""")
FENCE = re.compile(r"^\s*(```|~~~)")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")


def github_slug(heading: str) -> str:
    """The anchor GitHub gives a heading: lower case, markup and punctuation dropped, spaces to
    hyphens (hyphens and underscores kept)."""
    text = re.sub(r"`([^`]*)`", r"\1", heading)
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", text)  # a link keeps its text
    text = re.sub(r"<[^>]+>", "", text)
    text = text.strip().lower()
    kept = []
    for ch in text:
        if ch in "-_ ":
            kept.append("-" if ch == " " else ch)
        elif unicodedata.category(ch)[0] in "LN":
            kept.append(ch)
    return "".join(kept)


def markdown_lines(path: Path):
    """The file's lines outside fenced code blocks, with their numbers."""
    in_fence = False
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        if FENCE.match(line):
            in_fence = not in_fence
            continue
        if not in_fence:
            yield number, line


def anchors_of(path: Path, cache: dict) -> set:
    if path not in cache:
        seen: dict = {}
        anchors = set()
        for _, line in markdown_lines(path):
            match = HEADING.match(line)
            if not match:
                continue
            slug = github_slug(match.group(2))
            count = seen.get(slug, 0)
            seen[slug] = count + 1
            anchors.add(slug if count == 0 else f"{slug}-{count}")
        for match in re.finditer(r"""<a\s+(?:name|id)\s*=\s*["']([^"']+)["']""",
                                 path.read_text(encoding="utf-8")):
            anchors.add(match.group(1))
        cache[path] = anchors
    return cache[path]


def strip_inline_code(line: str) -> str:
    return re.sub(r"`[^`]*`", "", line)


def check_file(path: Path, root: Path, cache: dict) -> list:
    problems = []
    for number, line in markdown_lines(path):
        text = strip_inline_code(line)
        targets = [m.group(1) for m in INLINE_LINK.finditer(text)]
        targets += [m.group(1) for m in HTML_LINK.finditer(text)]
        for target in targets:
            if re.match(r"^[a-z][a-z0-9+.-]*:", target):  # http:, https:, mailto:
                continue
            file_part, _, anchor = target.partition("#")
            where = f"{path.relative_to(root)}:{number}: {target}"
            linked = (path.parent / file_part).resolve() if file_part else path
            try:
                linked.relative_to(root.resolve().parent)
            except ValueError:
                problems.append(f"{where}: leaves the checkout")
                continue
            if not linked.exists():
                problems.append(f"{where}: no such file")
                continue
            if anchor and linked.suffix == ".md" and anchor not in anchors_of(linked, cache):
                problems.append(f"{where}: {linked.name} has no heading with anchor #{anchor}")
    return problems


def markdown_files(root: Path):
    for path in sorted(root.rglob("*.md")):
        parts = path.relative_to(root).parts[:-1]
        if any(part in SKIPPED_DIRS or part.startswith(".") for part in parts):
            continue
        yield path


def main() -> int:
    root = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent
    cache: dict = {}
    problems, files = [], 0
    for path in markdown_files(root):
        files += 1
        problems += check_file(path, root, cache)
    for problem in problems:
        print(problem)
    if problems:
        print(f"check_links: {len(problems)} broken links in {files} markdown files")
        return 1
    print(f"check_links: every relative link resolves in {files} markdown files")
    return 0


if __name__ == "__main__":
    sys.exit(main())
