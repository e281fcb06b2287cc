"""Checking one scalar value against a parameter spec (shared by schema and catalog).

A spec is a plain dict such as ``{type: int, min: 2, max: 256, pow2: true}``.
The same function checks config files, --set overrides and catalog defaults,
which is what makes their messages identical.
"""
from __future__ import annotations

import math
import sys
from typing import Any, Dict, Optional

from .errors import Errors
from .units import UNITS, describe, parse_int, parse_quantity
from .yamlnode import Node

INT_TYPES = ("int", "address", "irq")
QUANTITY_TYPES = tuple(UNITS)
# Types whose value is a name checked later against the rest of the config.
REF_TYPES = ("port", "component")
SCALAR_TYPES = INT_TYPES + QUANTITY_TYPES + REF_TYPES + ("float", "bool", "string", "enum")


def convert(spec: Dict[str, Any], value: Any) -> Any:
    """Resolve a raw YAML value by type only (no range); ValueError on mismatch."""
    kind = spec["type"]
    if kind in INT_TYPES:
        return parse_int(value)
    if kind in QUANTITY_TYPES:
        return parse_quantity(kind, value)
    if kind == "float":
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError(f"expected a number, got {describe(value)}")
        # NaN and infinity have no JSON form and no physical meaning here.
        if isinstance(value, int) and abs(value) > sys.float_info.max or \
                isinstance(value, float) and not math.isfinite(value):
            raise ValueError(f"expected a finite number, got {describe(value)}")
        return float(value)
    if kind == "bool":
        if not isinstance(value, bool):
            raise ValueError(f"expected true or false, got {describe(value)}")
        return value
    if kind == "enum":
        values = [str(v) for v in spec["values"]]
        if not isinstance(value, str) or value not in values:
            from .errors import did_you_mean
            hint = did_you_mean(str(value), values) if isinstance(value, str) else ""
            return _raise(f"expected one of {', '.join(values)}, got {describe(value)}{hint}")
        return value
    if kind == "string":
        if not isinstance(value, str):
            raise ValueError(f"expected a string, got {describe(value)}")
        return value
    if kind in REF_TYPES:
        if not isinstance(value, str) or value == "":
            raise ValueError(f"expected a name, got {describe(value)}")
        return value
    raise ValueError(f"internal: unknown value type '{kind}'")


def _raise(message: str) -> Any:
    raise ValueError(message)


def bound(spec: Dict[str, Any], key: str) -> Optional[int]:
    """A range bound of the spec, resolved in the spec's own unit."""
    if key not in spec or spec[key] is None:
        return None
    raw = spec[key]
    if spec["type"] == "float":
        return float(raw)
    return convert({"type": spec["type"]}, raw) if spec["type"] in QUANTITY_TYPES else parse_int(raw)


# Integers and quantities reach the VP as unsigned 64-bit values.
UINT64_MAX = (1 << 64) - 1


def range_problem(spec: Dict[str, Any], raw: Any, value: Any) -> Optional[str]:
    """Why value violates the spec's constraints, or None."""
    problem = _spec_problem(spec, raw, value)
    if problem is None and spec["type"] in INT_TYPES + QUANTITY_TYPES and not 0 <= value <= UINT64_MAX:
        return f"{describe(raw)} is out of range 0..0x{UINT64_MAX:X} (an unsigned 64-bit value)"
    return problem


def _spec_problem(spec: Dict[str, Any], raw: Any, value: Any) -> Optional[str]:
    lo, hi = bound(spec, "min"), bound(spec, "max")
    lo_x = spec.get("min_exclusive", False)
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        if (lo is not None and (value < lo or (lo_x and value == lo))) or \
                (hi is not None and value > hi):
            lo_text, hi_text = spec.get("min", ""), spec.get("max", "")
            excluded = f" ({lo_text} excluded)" if lo_x else ""
            return f"{describe(raw)} is out of range {lo_text}..{hi_text}{excluded}"
        if spec.get("odd") and value % 2 == 0:
            return f"{describe(raw)} must be odd"
        if spec.get("pow2") and (value <= 0 or value & (value - 1)):
            return f"{describe(raw)} must be a power of two"
        mult = spec.get("multiple_of")
        if mult and value % parse_int(mult):
            return f"{describe(raw)} must be a multiple of {mult}"
    return None


def check_value(spec: Dict[str, Any], node: Node, path: str, errors: Errors) -> Any:
    """Resolved value of node, or None after recording an error."""
    if node.kind != "scalar":
        what = "a map" if node.kind == "map" else "a list"
        errors.add(node.loc, path, f"expected {expected_text(spec)}, got {what}")
        return None
    try:
        value = convert(spec, node.value)
    except ValueError as exc:
        errors.add(node.loc, path, str(exc))
        return None
    problem = range_problem(spec, node.value, value)
    if problem:
        errors.add(node.loc, path, problem)
        return None
    return value


def expected_text(spec: Dict[str, Any]) -> str:
    kind = spec["type"]
    if kind in QUANTITY_TYPES:
        return f"a {kind.replace('_', ' ')} such as '{UNITS[kind][1]}'"
    return {"int": "an integer", "address": "an address", "irq": "an interrupt number",
            "float": "a number", "bool": "true or false", "enum": "one of " +
            ", ".join(str(v) for v in spec.get("values", [])),
            "struct": "a map", "map": "a map", "list": "a list",
            "components": "a map of components"}.get(kind, "a name")
