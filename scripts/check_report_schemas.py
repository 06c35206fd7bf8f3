#!/usr/bin/env python3
"""Checks the JSON the CLI tests wrote (kept by tests/cli/cli_test_support.cpp) against the
schemas in docs/schemas: every `svogi render --report` file against render_report.schema.json,
every bench cell record (cell_NNNN.json) against bench_cell.schema.json, and the records of
`bench voxelizers`, `bench dynamic` and `bench scale` (voxelizers.json, dynamic.json,
scale.json) against theirs. Other JSON (validate's report, the stability and stage-plan suites'
records) has no schema file yet; it is counted, not checked. Fails when a file does not match, or when no file of a kind was
kept (the collection itself broke). Usage: check_report_schemas.py KEPT_DIR SCHEMA_DIR"""
import json
import pathlib
import re
import sys

import jsonschema


def main(kept, schemas):
    kept, schemas = pathlib.Path(kept), pathlib.Path(schemas)
    validators = {}
    kinds = [("render", "render_report.schema.json", r"\.render\.report\.json$"),
             ("cell", "bench_cell.schema.json", r"\.cell_\d+\.json$"),
             ("voxelizers", "bench_voxelizers.schema.json", r"\.bench\.voxelizers\.json$"),
             ("dynamic", "bench_dynamic.schema.json", r"\.bench\.dynamic\.json$"),
             ("scale", "bench_scale.schema.json", r"\.bench\.scale\.json$")]
    for kind, name, _ in kinds:
        schema = json.loads((schemas / name).read_text())
        jsonschema.Draft202012Validator.check_schema(schema)
        validators[kind] = jsonschema.Draft202012Validator(schema)
    counts = {kind: 0 for kind, _, _ in kinds}
    counts["other"] = 0
    problems = []
    for path in sorted(kept.glob("*.json")) if kept.is_dir() else []:
        kind = next((k for k, _, pattern in kinds if re.search(pattern, path.name)), None)
        if kind is None:
            counts["other"] += 1
            continue
        counts[kind] += 1
        try:
            record = json.loads(path.read_text())
        except json.JSONDecodeError as e:
            problems.append(f"{path.name}: not JSON: {e}")
            continue
        for error in validators[kind].iter_errors(record):
            where = "/".join(str(p) for p in error.absolute_path) or "(top)"
            problems.append(f"{path.name}: {where}: {error.message}")
    for p in problems:
        print(f"check_report_schemas: {p}")
    checked = ", ".join(f"{counts[kind]} {kind}" for kind, _, _ in kinds)
    print(f"check_report_schemas: checked {checked}; {counts['other']} other JSON files not "
          f"covered; {len(problems)} problems")
    missing = [kind for kind, _, _ in kinds if counts[kind] == 0]
    if missing:
        print(f"check_report_schemas: no {', '.join(missing)} record in {kept}: the CLI tests "
              "did not keep their reports")
        return 1
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
