"""JSON Schema validation for the tsep tests.

Uses the jsonschema package when it is installed; otherwise a small validator of the subset of
JSON Schema (draft 2020-12) that docs/schema/*.json use. Either way validate() returns a list of
error messages (empty when the document is valid).
"""

import re

try:
    import jsonschema  # type: ignore
except ImportError:  # the fallback below covers the keywords our schemas use
    jsonschema = None

_TYPES = {
    "object": lambda v: isinstance(v, dict),
    "array": lambda v: isinstance(v, list),
    "string": lambda v: isinstance(v, str),
    "boolean": lambda v: isinstance(v, bool),
    "null": lambda v: v is None,
    # bool is an int in Python but not a number in JSON
    "integer": lambda v: (isinstance(v, int) and not isinstance(v, bool))
    or (isinstance(v, float) and v.is_integer()),
    "number": lambda v: isinstance(v, (int, float)) and not isinstance(v, bool),
}

_SUPPORTED = {
    "$schema", "$id", "$defs", "$ref", "$comment", "title", "description", "examples", "type",
    "enum", "const", "properties", "required", "additionalProperties", "items", "minItems",
    "maxItems", "minimum", "maximum", "exclusiveMinimum", "pattern", "minLength", "anyOf",
    "oneOf", "allOf", "not", "if", "then", "else",
}


def _resolve(root, ref):
    if not ref.startswith("#/"):
        raise ValueError("only local $ref are supported: " + ref)
    node = root
    for part in ref[2:].split("/"):
        node = node[part]
    return node


def _check(schema, value, root, path, errors):
    if schema is True:
        return
    if schema is False:
        errors.append(f"{path}: not allowed")
        return
    unknown = set(schema) - _SUPPORTED
    if unknown:
        raise ValueError(f"schema keywords not supported by the fallback: {sorted(unknown)}")
    if "$ref" in schema:
        _check(_resolve(root, schema["$ref"]), value, root, path, errors)
    if "type" in schema:
        types = schema["type"] if isinstance(schema["type"], list) else [schema["type"]]
        if not any(_TYPES[t](value) for t in types):
            errors.append(f"{path}: {value!r} is not of type {types}")
            return
    if "const" in schema and value != schema["const"]:
        errors.append(f"{path}: {value!r} is not {schema['const']!r}")
    if "enum" in schema and value not in schema["enum"]:
        errors.append(f"{path}: {value!r} is not one of {schema['enum']}")
    if isinstance(value, dict):
        props = schema.get("properties", {})
        for key in schema.get("required", []):
            if key not in value:
                errors.append(f"{path}: missing required property {key!r}")
        extra = schema.get("additionalProperties", True)
        for key, sub in value.items():
            if key in props:
                _check(props[key], sub, root, f"{path}.{key}", errors)
            elif extra is False:
                errors.append(f"{path}: unexpected property {key!r}")
            elif isinstance(extra, dict):
                _check(extra, sub, root, f"{path}.{key}", errors)
    if isinstance(value, list):
        if "minItems" in schema and len(value) < schema["minItems"]:
            errors.append(f"{path}: fewer than {schema['minItems']} items")
        if "maxItems" in schema and len(value) > schema["maxItems"]:
            errors.append(f"{path}: more than {schema['maxItems']} items")
        if "items" in schema:
            for i, sub in enumerate(value):
                _check(schema["items"], sub, root, f"{path}[{i}]", errors)
    if _TYPES["number"](value):
        if "minimum" in schema and value < schema["minimum"]:
            errors.append(f"{path}: {value} < minimum {schema['minimum']}")
        if "maximum" in schema and value > schema["maximum"]:
            errors.append(f"{path}: {value} > maximum {schema['maximum']}")
        if "exclusiveMinimum" in schema and value <= schema["exclusiveMinimum"]:
            errors.append(f"{path}: {value} <= exclusiveMinimum {schema['exclusiveMinimum']}")
    if isinstance(value, str):
        if "minLength" in schema and len(value) < schema["minLength"]:
            errors.append(f"{path}: shorter than {schema['minLength']}")
        if "pattern" in schema and not re.search(schema["pattern"], value):
            errors.append(f"{path}: {value!r} does not match {schema['pattern']!r}")

    def passes(sub):
        errs = []
        _check(sub, value, root, path, errs)
        return not errs

    for sub in schema.get("allOf", []):
        _check(sub, value, root, path, errors)
    if "anyOf" in schema and not any(passes(s) for s in schema["anyOf"]):
        errors.append(f"{path}: matches none of anyOf")
    if "oneOf" in schema and sum(passes(s) for s in schema["oneOf"]) != 1:
        errors.append(f"{path}: does not match exactly one of oneOf")
    if "not" in schema and passes(schema["not"]):
        errors.append(f"{path}: matches a forbidden schema")
    if "if" in schema:
        branch = schema.get("then") if passes(schema["if"]) else schema.get("else")
        if branch is not None:
            _check(branch, value, root, path, errors)


def validate(instance, schema):
    """Errors of instance against schema, [] when valid."""
    if jsonschema is not None:
        validator_cls = jsonschema.validators.validator_for(schema)
        validator_cls.check_schema(schema)
        return [
            f"{'.'.join(str(p) for p in e.absolute_path) or '$'}: {e.message}"
            for e in validator_cls(schema).iter_errors(instance)
        ]
    errors = []
    _check(schema, instance, schema, "$", errors)
    return errors


def backend():
    return "jsonschema " + jsonschema.__version__ if jsonschema is not None else "built-in subset"
