#!/usr/bin/env python3
"""Validates every manifest.json under the given directories against schemas/<stage>.schema.json,
and every report.json (mesh-report's quality report) against schemas/report.schema.json.

Usage: validate_manifests.py SCHEMA_DIR ROOT [ROOT ...]
Fails if a manifest does not validate, if its stage has no schema, or if no manifest is found
(a validator that checked nothing must not pass).
"""
import json
import pathlib
import sys

import jsonschema


def files_named(roots, name):
    """Every file called `name` under the roots, outside hidden (temporary) directories."""
    return sorted(m for r in roots if r.exists() for m in r.rglob(name)
                  if not any(part.startswith(".") for part in m.relative_to(r).parts[:-1]))


def load_validator(schema_dir: pathlib.Path, stage: str):
    path = schema_dir / f"{stage}.schema.json"
    if not path.exists():
        raise SystemExit(f"no schema for stage '{stage}' ({path})")
    schema = json.loads(path.read_text())
    resolver = jsonschema.RefResolver(base_uri=schema_dir.resolve().as_uri() + "/", referrer=schema)
    cls = jsonschema.validators.validator_for(schema)
    cls.check_schema(schema)
    return cls(schema, resolver=resolver)


def main() -> int:
    schema_dir = pathlib.Path(sys.argv[1])
    roots = [pathlib.Path(p) for p in sys.argv[2:]]
    manifests = files_named(roots, "manifest.json")
    if not manifests:
        print(f"no manifest.json under {', '.join(map(str, roots))}: nothing validated", file=sys.stderr)
        return 1
    validators, failures, per_stage = {}, 0, {}
    for m in manifests:
        doc = json.loads(m.read_text())
        stage = doc.get("stage", "?")
        if stage not in validators:
            validators[stage] = load_validator(schema_dir, stage)
        errors = sorted(validators[stage].iter_errors(doc), key=lambda e: list(e.path))
        per_stage[stage] = per_stage.get(stage, 0) + 1
        for e in errors[:5]:
            failures += 1
            where = "/".join(str(p) for p in e.path) or "(top)"
            print(f"{m}: {where}: {e.message[:300]}", file=sys.stderr)
    for m in files_named(roots, "report.json"):
        if "report" not in validators:
            validators["report"] = load_validator(schema_dir, "report")
        errors = sorted(validators["report"].iter_errors(json.loads(m.read_text())),
                        key=lambda e: list(e.path))
        per_stage["report.json"] = per_stage.get("report.json", 0) + 1
        for e in errors[:5]:
            failures += 1
            where = "/".join(str(p) for p in e.path) or "(top)"
            print(f"{m}: {where}: {e.message[:300]}", file=sys.stderr)
    summary = ", ".join(f"{n} {s}" for s, n in sorted(per_stage.items()))
    print(f"validated {sum(per_stage.values())} files ({summary}); {failures} errors")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
