"""The ranges of schema/*.json as test cases: for each range keyword, a field
path, the modes under which it applies (the schema's if/then), a value just
outside and one just inside, and files built from a valid example with that
one field changed.

The schemas state each conditional range as
    "allOf": [{"if": {"required": [...], "properties": {"mode": {"enum": [...]}}}, "then": {...}}]
on the object holding the mode, so a case reaches the range by setting the
if's properties to its first allowed value. Ranges JSON Schema cannot state
(one field against another: ring_width <= 2 radius, min <= max...) stay in
the C++ validation; COMPANIONS keeps those satisfied while one field moves.
"""
import copy
import dataclasses
import json

# The keywords that bound a value; each occurrence in a schema is one range.
RANGE_KEYWORDS = ("minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum",
                  "minItems", "maxItems", "minLength", "maxLength", "not")
LOWER = ("minimum", "exclusiveMinimum")
UPPER = ("maximum", "exclusiveMaximum")

# A file that an emitter path of a generated scene names (copied next to the cases).
EMITTER_FILE = "preset.emitter.json"


@dataclasses.dataclass
class Condition:
    object_path: tuple   # the object the if applies to
    schema: dict         # the if
    settings: dict       # values that make the if hold, to merge into that object


@dataclasses.dataclass
class Range:
    keyword: str
    bound: object
    node: dict           # the schema object holding the keyword (its identity names the range)
    location: str        # "file#/json/pointer/keyword", for messages
    path: tuple          # the field, from the file's root
    is_integer: bool
    value_form: str      # "", or how a fixed-or-random value is written: "number", "value", "min", "max"
    conditions: list


class Walker:
    """Finds every range reachable from a schema's root, with its field path and conditions."""

    def __init__(self, schemas):
        self.schemas = schemas  # file name -> parsed schema
        self.ranges = []
        self.defaults = {}      # field path -> the schema's default there
        self.integers = set()   # the field paths of whole numbers
        self.enums = {}         # field path -> the names an enum field takes

    def walk_file(self, name):
        self._walk(self.schemas[name], name, "", (), [], None, "")
        for r in self.ranges:  # the then of an if states a bound, the field's own schema its type
            r.is_integer = r.is_integer or r.path in self.integers
        return self.ranges

    def _resolve(self, ref, file):
        target_file, _, pointer = ref.partition("#")
        file = target_file or file
        node = self.schemas[file]
        for part in pointer.split("/")[1:]:
            node = node[part]
        return node, file, pointer

    def _walk(self, node, file, pointer, path, conditions, integer, value_form):
        if "default" in node and path not in self.defaults:
            self.defaults[path] = node["default"]
        if "enum" in node and path not in self.enums:
            self.enums[path] = node["enum"]
        types = node.get("type", [])
        types = types if isinstance(types, list) else [types]
        if "integer" in types:
            integer = True
            self.integers.add(path)
        elif "number" in types:
            integer = False
        if "$ref" in node:
            target, target_file, target_pointer = self._resolve(node["$ref"], file)
            form = value_form
            if target_pointer.endswith(("/positive_value", "/unit_interval_value")):
                form = "number"
            self._walk(target, target_file, target_pointer, path, conditions, integer, form)
        for keyword in RANGE_KEYWORDS:
            if keyword in node:
                self.ranges.append(Range(keyword, node[keyword], node, f"{file}#{pointer}/{keyword}", path,
                                         bool(integer), value_form, list(conditions)))
        for key, child in node.get("properties", {}).items():
            form = key if value_form == "number" else ""
            self._walk(child, file, f"{pointer}/properties/{key}", path + (key,), conditions,
                       None, form)
        if isinstance(node.get("items"), dict):
            self._walk(node["items"], file, f"{pointer}/items", path + (0,), conditions, integer, "")
        for k, option in enumerate(node.get("oneOf", [])):
            self._walk(option, file, f"{pointer}/oneOf/{k}", path, conditions, integer, value_form)
        for k, part in enumerate(node.get("allOf", [])):
            at = f"{pointer}/allOf/{k}"
            if "if" in part:
                condition = Condition(path, part["if"], solve(part["if"]))
                self._walk(part["then"], file, at + "/then", path, conditions + [condition], integer, value_form)
            else:
                self._walk(part, file, at, path, conditions, integer, value_form)


def solve(if_schema):
    """Values for the properties an if names that make it hold: a const, or an enum's first."""
    settings = {}
    for key, rule in if_schema.get("properties", {}).items():
        if "const" in rule:
            settings[key] = rule["const"]
        elif "enum" in rule:
            settings[key] = rule["enum"][0]
        elif "properties" in rule:
            settings[key] = solve(rule)
        else:
            raise ValueError(f"cannot satisfy the condition {json.dumps(if_schema)}")
    return settings


def negations(condition, enums):
    """Settings that make a condition's if fail, one property at a time (a mode that does not use the field)."""
    out = []
    for key, rule in condition.schema.get("properties", {}).items():
        path = condition.object_path + (key,)
        if "properties" in rule:
            out += [{key: n} for n in negations(Condition(path, rule, {}), enums)]
            continue
        allowed = [rule["const"]] if "const" in rule else rule.get("enum", [])
        others = [v for v in enums.get(path, []) if v not in allowed]
        if others:
            out.append({key: others[0]})
    return out


def step(bound, integer):
    if integer:
        return 1
    return abs(bound) * 0.01 if bound != 0 else 0.001


def number_values(r):
    """(just outside, just inside) for a number's bound."""
    d = step(r.bound, r.is_integer)
    b = r.bound
    return {"minimum": (b - d, b), "exclusiveMinimum": (b, b + d),
            "maximum": (b + d, b), "exclusiveMaximum": (b, b - d)}[r.keyword]


def tighter(a, b):
    """Whether range a bounds the same quantity as b more tightly (b's edge is then out of reach)."""
    if a.keyword in UPPER and b.keyword in UPPER:
        return a.bound < b.bound or (a.bound == b.bound and a.keyword == "exclusiveMaximum" != b.keyword)
    if a.keyword in LOWER and b.keyword in LOWER:
        return a.bound > b.bound or (a.bound == b.bound and a.keyword == "exclusiveMinimum" != b.keyword)
    if a.keyword == b.keyword == "maxItems" or a.keyword == b.keyword == "maxLength":
        return a.bound < b.bound
    if a.keyword == b.keyword == "minItems" or a.keyword == b.keyword == "minLength":
        return a.bound > b.bound
    return False


def get(document, path):
    for part in path:
        document = document[part]
    return document


def container(document, path, defaults):
    """The object or list at path, created (from the schema's default where there is one) when missing."""
    node = document
    for k, part in enumerate(path):
        here = path[:k + 1]
        if isinstance(part, int):
            while len(node) <= part:
                node.append(copy.deepcopy(node[-1]) if node else filler(defaults, here))
        elif part not in node:
            empty = [] if k + 1 < len(path) and isinstance(path[k + 1], int) else {}
            node[part] = copy.deepcopy(defaults.get(here, empty))
        node = node[part]
    return node


def filler(defaults, path):
    """An item for a list that needs one more: the default's, or a neutral number or object."""
    listed = defaults.get(path[:-1])
    if isinstance(listed, list) and listed:
        return copy.deepcopy(listed[0])
    return 0.5 if path[-2:-1] == ("durations",) else {}


def merge(target, settings):
    for key, value in settings.items():
        if isinstance(value, dict) and isinstance(target.get(key), dict):
            merge(target[key], value)
        else:
            target[key] = copy.deepcopy(value)


def breaking_values(r, base_value):
    """(just outside, just inside) for r's field, as JSON values."""
    if r.keyword in ("minItems", "maxItems"):
        items = base_value if isinstance(base_value, list) and base_value else None
        if r.path == ("emitters",):  # instances naming one file: cheap to read, whatever their number
            items = [{"emitter": EMITTER_FILE}]
        n_out = r.bound - 1 if r.keyword == "minItems" else r.bound + 1
        return ("items", n_out, items), ("items", r.bound, items)
    if r.keyword in ("minLength", "maxLength"):
        n_out = r.bound - 1 if r.keyword == "minLength" else r.bound + 1
        inside = EMITTER_FILE if r.path[-1:] == ("emitter",) else "a" * r.bound
        return "a" * n_out, inside
    if r.keyword == "not":
        rule = r.bound
        if "const" in rule:  # a vector that must not be zero
            return rule["const"], [0.0, 0.0, 1.0]
        if "properties" in rule:  # fields that must not all be the given values
            outside = {key: sub["const"] for key, sub in rule["properties"].items()}
            inside = dict(outside)
            inside[list(inside)[-1]] = 1.0
            return ("merge", outside), ("merge", inside)
        raise ValueError(f"{r.location}: no way to break {json.dumps(rule)}")
    return number_values(r)


def place(document, r, value, inside_value, defaults):
    """Writes value at r's field (the other end of a random value staying inside)."""
    parent_path, key = r.path[:-1], r.path[-1]
    if isinstance(value, tuple) and value[0] == "merge":
        merge(container(document, r.path, defaults), value[1])
        return
    if isinstance(value, tuple) and value[0] == "items":
        _, n, items = value
        parent = container(document, parent_path, defaults)
        listed = defaults.get(r.path)
        source = items or (listed if isinstance(listed, list) and listed else [filler(defaults, r.path + (0,))])
        # the last item repeated: curve keys stay sorted by t
        parent[key] = copy.deepcopy(source[:n] + [source[-1]] * (n - len(source)))
        return
    if r.value_form in ("min", "max"):  # the other end inside, and min <= max (checked in every mode)
        low, high = (value, max(value, inside_value)) if r.value_form == "min" else (min(value, inside_value), value)
        container(document, parent_path[:-1], defaults)[parent_path[-1]] = {"min": low, "max": high}
        return
    if r.value_form == "value":
        container(document, parent_path[:-1], defaults)[parent_path[-1]] = {"value": value}
        return
    parent = container(document, parent_path, defaults)
    if isinstance(key, int):
        container(document, r.path, defaults)  # the list grows to hold the item
    parent[key] = value


def keep_relations(document, path, value):
    """Keeps the rules between fields that the schemas cannot state satisfied (COMPANIONS)."""
    for suffix, fix in COMPANIONS.items():
        if tuple(path[-len(suffix):]) == suffix:
            fix(get(document, path[:len(path) - len(suffix) + 1]), value)  # the object suffix[0] names
    if "sub_emitters" in path:
        _name_a_child(document, path)


def _name_a_child(document, path):
    """A sub-emitter link names another emitter of the scene: a copy of its parent, "child"."""
    k = path.index("sub_emitters")
    emitters = get(document, path[:k - 1])
    naming = path[-1] == "emitter"  # the case moves the name itself: the child takes it
    name = get(document, path) if naming else "child"
    if not isinstance(name, str):
        return
    if not any(isinstance(e, dict) and e.get("name") == name for e in emitters):
        child = copy.deepcopy(emitters[path[k - 1]])
        child["name"] = name
        child.pop("sub_emitters", None)
        emitters.append(child)
    if naming:
        return
    links = get(document, path[:k + 1])
    for link in ([get(document, path[:k + 2])] if len(path) > k + 1 else links):
        if isinstance(link, dict):
            link["emitter"] = name


def _shape_radius(shape, radius):
    shape["ring_width"] = 0.0   # <= 2 radius
    shape["thickness"] = 0.0    # <= radius


def _lifetime_max(lifetime, maximum):
    lifetime["min"] = maximum   # min <= max


def _even_durations(interval, _):
    durations = interval.get("durations", [])
    if len(durations) % 2:      # an even number, summing to > 0
        durations.append(0.5)


def _static_friction(material, static):
    if isinstance(static, (int, float)):
        material["dynamic_friction"] = min(static, 0.5)  # dynamic <= static


def _grid_spacing(debug, spacing):
    if isinstance(spacing, (int, float)) and spacing > 0:
        debug["grid_half_size"] = 10 * spacing  # at most 500 spacings


def _grouped(collider, group):
    if group:  # a collision group needs inter-collisions (and the global space, the default)
        collider["inter_collisions"] = True
        if collider.get("type", "none") == "none":
            collider["type"] = "sphere"


def _count_max(item, maximum):
    if isinstance(maximum, int):
        item["count_min"] = 0  # count_min <= count_max


def _count_min(item, minimum):
    if isinstance(minimum, int):
        item["count_max"] = max(minimum, item.get("count_max", 10))  # count_min <= count_max


def _moving_collider(colliders, _):
    colliders[0]["kinematic"] = True  # only a kinematic collider may have a motion


COMPANIONS = {
    ("shape", "radius"): _shape_radius,
    ("lifetime", "max"): _lifetime_max,
    ("interval", "durations", 0): _even_durations,
    ("debug", "grid_spacing"): _grid_spacing,
    ("collider", "static_friction"): _static_friction,  # an emitter's particles
    ("collider", "collision_group"): _grouped,
    (0, "static_friction"): _static_friction,           # a scene's colliders[0]
    (0, "count_max"): _count_max,  # bursts and sub-emitter links
    (0, "count_min"): _count_min,
    ("colliders", 0, "motion", "radius"): _moving_collider,
    ("colliders", 0, "motion", "axis"): _moving_collider,
    ("colliders", 0, "motion", "period"): _moving_collider,
}


@dataclasses.dataclass
class Case:
    range: Range
    outside: dict
    inside: dict | None  # None: another range bounds the field more tightly here
    hidden: list         # the outside value in each mode that does not use the field: no range applies


def apply(prepared, r, value, inside, defaults):
    document = copy.deepcopy(prepared)
    place(document, r, value, inside, defaults)
    keep_relations(document, r.path, value)
    return document


def build_cases(ranges, defaults, enums, base, holds):
    """For each range, the base with the range's modes set and its field just outside / just inside.

    holds(condition, document) says whether a condition's if holds in a document (for the ranges
    that are in force in the inside file)."""
    cases = []
    for r in ranges:
        prepared = copy.deepcopy(base)
        for condition in r.conditions:
            merge(container(prepared, condition.object_path, defaults), condition.settings)
        try:
            base_value = get(prepared, r.path)
        except (KeyError, IndexError, TypeError):
            base_value = None
        outside, inside = breaking_values(r, base_value)
        documents = [apply(prepared, r, value, inside, defaults) for value in (outside, inside)]
        in_force = [o for o in ranges if o is not r and o.path == r.path and tighter(o, r)
                    and all(holds(c, documents[1]) for c in o.conditions)]
        hidden = []
        for condition in r.conditions:
            for settings in negations(condition, enums):
                unused = copy.deepcopy(prepared)
                merge(container(unused, condition.object_path, defaults), settings)
                hidden.append(apply(unused, r, outside, inside, defaults))
        cases.append(Case(r, documents[0], None if in_force else documents[1], hidden))
    return cases


def field_name(path):
    text = ""
    for part in path:
        text += f"[{part}]" if isinstance(part, int) else ("." if text else "") + part
    return text
