"""The ranges docs/file-format.md states, in its field tables' "allowed" column, must be in the
schemas: the same keyword and bound at the same field, conditional exactly when the column
names the modes that use the field (after its ';'), on those very modes.

Rules between fields (">= min", "> near_plane") and "finite" are the C++ validation's alone:
JSON Schema cannot state them (and JSON has no infinities).
"""
import re

# Parts of the column that are not a range a schema can state.
NOT_A_RANGE = {
    "finite", "finite (0 .. 1 usual)", "required", ">= min", "> box_min on every axis", "> near_plane",
    "!= from", "sum > 0", "at most 500 spacings", "not all three 0", "as colour", "quads", "unless constant",
    "x, z in (-180, 180], y in [-90, 90] when written", "<= static_friction", "none unless `kinematic`",
    "!= to", "at most columns x rows", "below the frames used", ">= count_min",
}

# Ranges stated unconditionally in the schemas although the column names modes, with the reason.
UNCONDITIONAL = {
    ("spawning.count", "minimum"): "a whole number >= 0 is what the reader takes, whatever the mode",
    ("spawning.interval.durations", "maxItems"): "the reader takes at most 1024 values, whatever the mode",
    ("render.color.base[0]", "minimum"):
        "render::validate() checks color.base whatever the driver and source (the column says constant, curve)",
}

NUMBER = r"(-?[0-9][0-9.e+]*)"
PATTERNS = [  # (regex, [(keyword, group of the bound)])
    (rf"^(?:>=) {NUMBER}$", [("minimum", 1)]),
    (rf"^(?:>) {NUMBER}$", [("exclusiveMinimum", 1)]),
    (rf"^(?:<=) {NUMBER}$", [("maximum", 1)]),
    (rf"^{NUMBER} \.\. {NUMBER}$", [("minimum", 1), ("maximum", 2)]),
    (rf"^{NUMBER} \.\. [0-9 ]*radius$", [("minimum", 1)]),
    (rf"^null or {NUMBER} \.\. {NUMBER}$", [("minimum", 1), ("maximum", 2)]),
    (rf"^\({NUMBER}, {NUMBER}\]$", [("exclusiveMinimum", 1), ("maximum", 2)]),
    (rf"^(?:strictly inside )?\({NUMBER}, {NUMBER}\)$", [("exclusiveMinimum", 1), ("exclusiveMaximum", 2)]),
    (rf"^\[{NUMBER}, {NUMBER}\)$", [("minimum", 1), ("exclusiveMaximum", 2)]),
    (r"^non-zero$", [("not", None)]),
    (r"^at most ([0-9]+)$", [("maxItems", 1)]),
    (r"^non-empty$", [("minLength", "1")]),
    (r"^at most ([0-9]+) bytes$", [("maxLength", 1)]),
    (r"^an even number \(([0-9]+) \.\. ([0-9]+)\)$", [("minItems", 1), ("maxItems", 2)]),
]
# "each" applies to a vector's components, "values" to a curve's, "colours each" to a gradient's.
PREFIXES = [("colours each ", ("keys", 0, "color", 0)), ("each ", (0,)), ("values ", ("keys", 0, "value"))]


def table_rows(text):
    """(field, allowed) of every field table row."""
    for line in text.splitlines():
        m = re.match(r"^\| `([^`]+)` \|[^|]*\|[^|]*\|[^|]*\|([^|]*)\|", line)
        if m and m.group(2).strip():
            yield m.group(1), m.group(2).strip()


def split_parts(rule):
    """Comma-separated parts, keeping intervals such as "(0, 1]" whole."""
    parts, depth, start = [], 0, 0
    for k, ch in enumerate(rule):
        depth += ch in "([" and 1 or ch in ")]" and -1 or 0
        if ch == "," and depth == 0:
            parts.append(rule[start:k].strip())
            start = k + 1
    parts.append(rule[start:].strip())
    return parts


def expected_ranges(rule):
    """[(component suffix, keyword, bound)] of a column's rule; raises ValueError for an unknown one."""
    if rule in NOT_A_RANGE:
        return []
    out = []
    for part in split_parts(rule):
        if part in NOT_A_RANGE:
            continue
        part = re.sub(r" \(`k[A-Za-z]+`\)$", "", part)  # the constant that holds the bound, named
        suffix = ()
        for prefix, path in PREFIXES:
            if part.startswith(prefix):
                part, suffix = part[len(prefix):], path
                break
        for regex, keywords in PATTERNS:
            m = re.match(regex, part)
            if m:
                for keyword, group in keywords:
                    bound = None if group is None else m.group(group) if isinstance(group, int) else group
                    out.append((suffix, keyword, bound))
                break
        else:
            raise ValueError(part)
    return out


def instance_paths(field):
    """Where a documented field sits in the files: emitter fields in emitter files and inline in scenes."""
    parts = tuple(field.replace("[]", ".[]").split("."))
    parts = tuple(0 if p == "[]" else p for p in parts)
    if parts[0] in ("world", "view", "emitters", "colliders", "volumes", "force_fields"):
        return [("scene", parts)]
    return [("emitter", parts), ("scene", ("emitters", 0, "emitter") + parts)]


def allowed_values(if_schema):
    """The values each property an if names may take, nested objects' too: [set]."""
    out = []
    for key, rule in if_schema.get("properties", {}).items():
        if "properties" in rule:
            out += allowed_values(rule)
        elif rule.get("const") is True:  # a switch: the row names the mode by the switch's name ("enabled")
            out.append({key})
        else:
            out.append(set([rule["const"]] if "const" in rule else rule.get("enum", [])))
    return out


def modes_disagree(modes, conditions):
    """Why the modes a row names are not the values the schema's conditions allow, or "".

    Each named mode must be a value a condition allows, and a mode property the row names
    at all must be named whole (a row may leave a property implicit: the boundary's type
    for its restitution)."""
    named = set(modes)
    allowed = [values for c in conditions for values in allowed_values(c.schema)]
    if not named <= set().union(*allowed):
        return f"the schema's conditions allow {sorted(set().union(*allowed))}"
    for values in allowed:
        if named & values and not values <= named:
            return f"the schema's condition allows {sorted(values)}"
    return ""


def same_bound(a, b):
    if b is None:
        return True
    try:
        return float(a) == float(b)
    except (TypeError, ValueError):
        return False


def check(doc_text, ranges_by_kind, fail):
    """ranges_by_kind: "emitter"/"scene" -> the Walker's ranges of that file; fail(text) reports."""
    count = 0
    for field, allowed in table_rows(doc_text):
        rule, _, modes = allowed.partition(";")
        rule = rule.strip()
        if not modes and re.fullmatch(r"[a-z_]+(, [a-z_]+)*", rule) and rule not in ("finite", "required"):
            continue  # only the modes that use the field
        try:
            expected = expected_ranges(rule)
        except ValueError as e:
            fail(f"docs/file-format.md: {field}: cannot read the rule {str(e)!r} (add a pattern or NOT_A_RANGE)")
            continue
        for suffix, keyword, bound in expected:
            count += 1
            for kind, path in instance_paths(field):
                path = path + suffix
                found = [r for r in ranges_by_kind[kind] if r.path == path and r.keyword == keyword
                         and same_bound(r.bound, bound)]
                name = field + "".join(f"[{p}]" if isinstance(p, int) else "." + p for p in suffix)
                if not found:
                    fail(f"docs/file-format.md: {name}: {keyword} {bound} ({allowed}) is not in the {kind} schema")
                    continue
                conditional = all(r.conditions for r in found)
                if (name, keyword) in UNCONDITIONAL:
                    continue
                if bool(modes.strip()) != conditional:
                    fail(f"docs/file-format.md: {name}: {keyword} {bound} is "
                         f"{'conditional' if conditional else 'unconditional'} in the {kind} schema, "
                         f"the document says {allowed!r}")
                elif re.fullmatch(r"[a-z_]+(, [a-z_]+)*", modes.strip()):  # not "unless constant"
                    for r in found:
                        why = modes_disagree(modes.strip().split(", "), r.conditions)
                        if why:
                            fail(f"docs/file-format.md: {name}: {keyword} {bound} applies in {modes.strip()}, "
                                 f"but {why} ({r.location})")
    return count
