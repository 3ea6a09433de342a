#!/usr/bin/env python3
"""Validates every JSON sample under tests/data/ and scenes/ against schema/*.schema.json.

Exits 77 (the test is skipped) when the jsonschema module is missing.
Usage: validate_samples.py <repository root>
"""
import json
import pathlib
import sys

try:
    import jsonschema
except ImportError:
    print("python3-jsonschema is not installed: skipped")
    sys.exit(77)


def main(root: pathlib.Path) -> int:
    schemas = {p.name: json.loads(p.read_text()) for p in (root / "schema").glob("*.schema.json")}
    try:  # jsonschema >= 4.18
        from referencing import Registry, Resource

        registry = Registry().with_resources(
            (name, Resource.from_contents(schema)) for name, schema in schemas.items())

        def validator(name):
            return jsonschema.Draft202012Validator(schemas[name], registry=registry)
    except ImportError:  # Debian 12's 4.10
        def validator(name):
            resolver = jsonschema.RefResolver(base_uri="", referrer=schemas[name], store=schemas)
            return jsonschema.Draft202012Validator(schemas[name], resolver=resolver)

    for schema in schemas.values():
        jsonschema.Draft202012Validator.check_schema(schema)
    failures = 0
    checked = 0
    # The format samples, and the sample scenes users start from.
    samples = sorted((root / "tests" / "data").rglob("*.json")) + sorted((root / "scenes").rglob("*.json"))
    for sample in samples:
        kind = "mote.scene.schema.json" if sample.name.endswith(".scene.json") else "mote.emitter.schema.json"
        errors = list(validator(kind).iter_errors(json.loads(sample.read_text())))
        for error in errors:
            print(f"{sample}: {'.'.join(str(p) for p in error.absolute_path)}: {error.message}")
        failures += len(errors)
        checked += 1
    print(f"{checked} samples checked, {failures} problems")
    return 1 if failures or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main(pathlib.Path(sys.argv[1])))
