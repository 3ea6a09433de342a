#!/usr/bin/env python3
"""The JSON Schemas (schema/*.json) carry the C++ validation's ranges, checked with a standard
validator (jsonschema, draft 2020-12):

- every example scene, preset and format sample passes the schemas (and `mote validate`);
- for every range in the schemas (minimum, exclusiveMinimum, maximum, exclusiveMaximum,
  minItems, maxItems, minLength, maxLength, not), a copy of a valid example with that one field
  just outside the range (its modes set so that the range applies) fails the schema, for that
  very range, and fails `mote validate` (exit 1) with a problem at that field; the same copy
  with the field just inside passes both, and so does the copy just outside in each mode that
  does not use the field (a hidden field never blocks a file);
- every range keyword in the schemas is reached by such a case;
- every range docs/file-format.md states is in the schemas (documented_ranges.py);
- the emitter file's fields and the scene's inline emitter ($defs/emitter) are the same schema;
- a look file's fields (mote.look.schema.json) are an emitter's "render" fields, each a $ref to it,
  and its ranges are checked as the others' are, from the version 6 sample look.

Usage: check_schemas.py --root REPO [--mote PATH_TO_MOTE] [--work DIR]
Without --mote only the schema side is checked.
"""
import argparse
import json
import pathlib
import shutil
import subprocess
import sys

import jsonschema

import documented_ranges
import range_cases

EMITTER_SCHEMA = "mote.emitter.schema.json"
SCENE_SCHEMA = "mote.scene.schema.json"
LOOK_SCHEMA = "mote.look.schema.json"
HEADER = ("$schema", "format", "version", "generator")
SUFFIXES = {EMITTER_SCHEMA: ".emitter.json", SCENE_SCHEMA: ".scene.json", LOOK_SCHEMA: ".look.json"}


def make_validators(schemas):
    """name -> Draft 2020-12 validator that resolves references between the schema files."""
    try:  # jsonschema >= 4.18
        from referencing import Registry, Resource

        registry = Registry().with_resources((n, Resource.from_contents(s)) for n, s in schemas.items())
        return {n: jsonschema.Draft202012Validator(s, registry=registry) for n, s in schemas.items()}
    except ImportError:  # Debian 12's 4.10
        return {n: jsonschema.Draft202012Validator(
                    s, resolver=jsonschema.RefResolver(base_uri="", referrer=s, store=schemas))
                for n, s in schemas.items()}


def range_locations(schemas):
    """(id of the schema object, keyword) -> "file#pointer" for every range keyword in the files."""
    found = {}

    def visit(node, file, pointer):
        if isinstance(node, dict):
            for keyword in range_cases.RANGE_KEYWORDS:
                if keyword in node and not (keyword == "not" and pointer.endswith("/properties")):
                    found[(id(node), keyword)] = f"{file}#{pointer}/{keyword}"
            for key, child in node.items():
                if key not in ("default", "const", "enum", "if"):
                    visit(child, file, f"{pointer}/{key}")
        elif isinstance(node, list):
            for k, child in enumerate(node):
                visit(child, file, f"{pointer}/{k}")

    for name, schema in schemas.items():
        visit(schema, name, "")
    return found


def failed_keywords(errors):
    """(id of the schema object, keyword) of every error, those inside oneOf's alternatives too."""
    out = set()
    for e in errors:
        out.add((id(e.schema), e.validator))
        out |= failed_keywords(e.context or [])
    return out


class Report:
    def __init__(self):
        self.failures = []

    def fail(self, text):
        self.failures.append(text)
        print("FAIL " + text)


def examples(root):
    """Every example users start from: the sample scenes and the presets of `mote new`."""
    catalog = json.loads((root / "presets" / "catalog.json").read_text())
    files = sorted((root / "scenes").glob("*.scene.json"))
    files += [root / entry["file"] for entry in catalog if root / entry["file"] not in files]
    return files


def schema_for(document):
    return {"mote.scene": SCENE_SCHEMA, "mote.look": LOOK_SCHEMA}.get(document.get("format"), EMITTER_SCHEMA)


def mote_validate(mote, files):
    """(exit status, file -> (ok, [(path, rule) of each error])) of one `mote validate --json` run."""
    done = subprocess.run([str(mote), "validate", "--json", *map(str, files)], capture_output=True, text=True,
                          timeout=600)
    verdicts = {}
    if done.stdout.strip():
        for f in json.loads(done.stdout)["files"]:
            errors = [(p["path"], p["message"]) for p in f["problems"] if p["severity"] == "error"]
            verdicts[f["file"]] = (f["ok"], errors)
    return done.returncode, verdicts, done.stderr


def at_field(cpp_path, field):
    """Whether a C++ problem's path names the field (a vector's component is the vector,
    a number standing for {"value": x} is its value)."""
    return (cpp_path == field or cpp_path == field + ".value" or
            (field.startswith(cpp_path + "[") and field[len(cpp_path) + 1:-1].isdigit()))


def check_samples(root, validators, mote, report):
    samples = examples(root) + sorted((root / "tests" / "data").rglob("*.json"))
    for sample in samples:
        document = json.loads(sample.read_text())
        for error in validators[schema_for(document)].iter_errors(document):
            report.fail(f"{sample}: {range_cases.field_name(error.absolute_path)}: {error.message}")
    if mote:
        status, verdicts, stderr = mote_validate(mote, examples(root))
        if status != 0:
            report.fail(f"mote validate refuses an example (exit {status}):\n{stderr}")
    print(f"{len(samples)} examples and samples pass the schemas")


def check_documented(root, schemas, report):
    ranges = {"emitter": range_cases.Walker(schemas).walk_file(EMITTER_SCHEMA),
              "scene": range_cases.Walker(schemas).walk_file(SCENE_SCHEMA)}
    count = documented_ranges.check((root / "docs" / "file-format.md").read_text(), ranges, report.fail)
    print(f"{count} ranges of docs/file-format.md are in the schemas")


def check_copies(schemas, report):
    emitter = schemas[EMITTER_SCHEMA]
    fields = {k: v for k, v in emitter["properties"].items() if k not in HEADER}
    if fields != emitter["$defs"]["emitter"]["properties"]:
        report.fail(f"{EMITTER_SCHEMA}: $defs/emitter/properties must equal the file's properties less "
                    "$schema, format, version and generator (an inline emitter is an emitter file's fields)")
    look = {k: v for k, v in schemas[LOOK_SCHEMA]["properties"].items() if k not in HEADER}
    render = {k: {"$ref": f"{EMITTER_SCHEMA}#/$defs/render/properties/{k}"}
              for k in emitter["$defs"]["render"]["properties"]}
    if look != render:
        report.fail(f"{LOOK_SCHEMA}: its properties less the header must be one $ref per property of "
                    f"{EMITTER_SCHEMA}#/$defs/render, in order (a look file holds an emitter's \"render\" fields)")


def write_cases(work, name, base, walker, validators):
    def holds(condition, document):
        try:
            obj = range_cases.get(document, condition.object_path)
        except (KeyError, IndexError, TypeError):
            obj = {}
        return jsonschema.Draft202012Validator(condition.schema).is_valid(obj)

    ranges = walker.walk_file(name)
    cases = range_cases.build_cases(ranges, walker.defaults, walker.enums, base, holds)
    suffix = SUFFIXES[name]
    stem = name.split(".")[1]
    written = []
    def write(document, label):
        if document is None:
            return None
        path = work / f"{label}{suffix}"
        path.write_text(json.dumps(document, indent=1))
        return path

    for k, case in enumerate(cases):
        label = f"{stem}{k:03d}"
        hidden = [write(d, f"{label}.hidden{j}") for j, d in enumerate(case.hidden)]
        written.append((name, case, write(case.outside, label + ".outside"), write(case.inside, label + ".inside"),
                        hidden))
    return written


def check_valid(name, what, case_file, document, validators, verdicts, report, why):
    for e in validators[name].iter_errors(document):
        report.fail(f"{what}: the schema refuses {case_file.name}, {why}: "
                    f"{range_cases.field_name(e.absolute_path)}: {e.message[:200]}")
    if verdicts is not None:
        ok, problems = verdicts.get(str(case_file), (None, []))
        if ok is not True:
            report.fail(f"{what}: mote validate refuses {case_file.name}, {why}: " + "; ".join(m for _, m in problems))


def check_case(name, case, outside, inside, hidden, validators, verdicts, report):
    """The schema and mote validate agree on one range; returns whether the range was hit."""
    r = case.range
    field = range_cases.field_name(r.path)
    what = f"{r.location} ({field}, {r.keyword} {json.dumps(r.bound)})"
    errors, hit = [], False
    for error in validators[name].iter_errors(case.outside):  # lazily: 100001 instances are slow to check
        errors.append(error)
        hit = (id(r.node), r.keyword) in failed_keywords([error])
        if hit:
            break
    if not errors:
        report.fail(f"{what}: the schema accepts {outside.name}")
    elif not hit:
        report.fail(f"{what}: the schema refuses {outside.name} for another reason: "
                    + "; ".join(e.message[:200] for e in errors))
    if case.inside is not None:
        check_valid(name, what, inside, case.inside, validators, verdicts, report, "just inside")
    for document, case_file in zip(case.hidden, hidden):
        check_valid(name, what, case_file, document, validators, verdicts, report, "in a mode without the field")
    if verdicts is not None:
        ok, problems = verdicts.get(str(outside), (None, []))
        if ok is not False:
            report.fail(f"{what}: mote validate accepts {outside.name}")
        elif not any(at_field(p, field) for p, _ in problems):
            report.fail(f"{what}: mote validate refuses {outside.name}, but not at {field}: "
                        + "; ".join(m for _, m in problems))
    return hit


def check_ranges(root, schemas, validators, mote, work, report):
    if work.exists():
        shutil.rmtree(work)
    work.mkdir(parents=True)
    # The emitter every instance of the emitter-count cases names: small
    # enough that the most instances a scene may hold (100,000) stay within
    # the world's total of particles (kMaxWorldParticles, 1e8).
    emitter = json.loads((root / "presets" / "continuous.emitter.json").read_text())
    emitter["spawning"]["max_particles"] = 1000
    (work / range_cases.EMITTER_FILE).write_text(json.dumps(emitter, indent=2))
    bases = {EMITTER_SCHEMA: root / "presets" / "burst.emitter.json",
             SCENE_SCHEMA: root / "scenes" / "fountain.scene.json",  # a complete file: every field written
             LOOK_SCHEMA: root / "tests" / "data" / "v6" / "showcase.look.json"}
    written = []
    for name, base in bases.items():
        written += write_cases(work, name, json.loads(base.read_text()), range_cases.Walker(schemas), validators)

    verdicts = None
    if mote:
        outside = [w[2] for w in written]
        valid = [f for w in written for f in [w[3]] + w[4] if f is not None]
        status_out, verdicts, _ = mote_validate(mote, outside)
        status_in, valid_verdicts, _ = mote_validate(mote, valid)
        verdicts.update(valid_verdicts)
        if status_out != 1:
            report.fail(f"mote validate on the files outside the ranges: exit {status_out}, expected 1")
        if status_in != 0:
            report.fail(f"mote validate on the files just inside the ranges, or outside in modes that do not "
                        f"use the field: exit {status_in}, expected 0")

    hit = set()
    for name, case, outside, inside, hidden in written:
        if check_case(name, case, outside, inside, hidden, validators, verdicts, report):
            hit.add((id(case.range.node), case.range.keyword))
    locations = range_locations(schemas)
    for key, location in sorted(locations.items(), key=lambda kv: kv[1]):
        if key not in hit:
            report.fail(f"{location}: no case reaches this range")
    edges = sum(1 for w in written if w[3] is None)
    hidden = sum(len(w[4]) for w in written)
    print(f"{len(locations)} ranges in the schemas, {len(written)} cases "
          f"({edges} without an inside file: a tighter range holds there; {hidden} files with the field "
          f"outside in a mode that does not use it); files in {work}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", type=pathlib.Path, required=True, help="the repository")
    parser.add_argument("--mote", type=pathlib.Path, help="the mote executable (leave out: the schemas only)")
    parser.add_argument("--work", type=pathlib.Path, help="folder for the generated files (replaced)")
    args = parser.parse_args()
    schemas = {p.name: json.loads(p.read_text()) for p in sorted((args.root / "schema").glob("*.schema.json"))}
    for schema in schemas.values():
        jsonschema.Draft202012Validator.check_schema(schema)
    validators = make_validators(schemas)
    report = Report()
    check_copies(schemas, report)
    check_documented(args.root, schemas, report)
    check_samples(args.root, validators, args.mote, report)
    check_ranges(args.root, schemas, validators, args.mote, args.work or pathlib.Path("schema-cases"), report)
    print(f"{len(report.failures)} failures" if report.failures else "schemas and mote validate agree")
    return 1 if report.failures else 0


if __name__ == "__main__":
    sys.exit(main())
