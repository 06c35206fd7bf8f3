#!/usr/bin/env python3
"""Checks the JSON the CLI tests wrote (kept by tests/cli/cli_test_support.cpp) against the
schemas in docs/schemas: every `svogi render --report` file against render_report.schema.json,
every bench cell record (cell_NNNN.json) against bench_cell.schema.json. Other JSON (validate's
report, the bench suites' records) has no schema file yet; it is counted, not checked.
Fails when a file does not match, or when no file of either kind was kept (the collection
itself broke). Usage: check_report_schemas.py KEPT_DIR SCHEMA_DIR"""
import json
import pathlib
import re
import sys

import jsonschema


def main(kept, schemas):
    kept, schemas = pathlib.Path(kept), pathlib.Path(schemas)
    validators = {}
    for kind, name in [("render", "render_report.schema.json"), ("cell", "bench_cell.schema.json")]:
        schema = json.loads((schemas / name).read_text())
        jsonschema.Draft202012Validator.check_schema(schema)
        validators[kind] = jsonschema.Draft202012Validator(schema)
    counts = {"render": 0, "cell": 0, "other": 0}
    problems = []
    for path in sorted(kept.glob("*.json")) if kept.is_dir() else []:
        if path.name.endswith(".render.report.json"):
            kind = "render"
        elif re.search(r"\.cell_\d+\.json$", path.name):
            kind = "cell"
        else:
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
    print(f"check_report_schemas: {counts['render']} render reports, {counts['cell']} bench "
          f"cell records checked; {counts['other']} other JSON files not covered; "
          f"{len(problems)} problems")
    if counts["render"] == 0 or counts["cell"] == 0:
        print(f"check_report_schemas: no render report or no bench cell in {kept}: the CLI "
              "tests did not keep their reports")
        return 1
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
