"""The sweep spec: YAML checked key by key, errors as FILE:LINE:COL (exit 2).

    base: ../configs/census_640x480.yaml      # paths relative to the spec file
    firmware: ../build/sw/apps/census_stereo.elf
    args: [--width, 640, --height, 480, --frames, 3]
    max_time: 1s
    design: grid                              # grid | random | lhs
    samples: 20                               # random, lhs
    seed: 1
    parameters:
      clock: {set: "components.*.clock", values: [100MHz, 150MHz]}
      ii: {set: "components.{mean_left,mean_right}.ii", range: {from: 1, to: 3}}
      eff: {set: components.ddr.efficiency, uniform: [0.5, 0.9]}
    derived:
      dma_clock: {set: "components.{dma_left,dma_right}.clock", expr: "clock"}
    constraints: ["ii <= 2 or clock >= 150000000"]
"""
from __future__ import annotations

import os
import re
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional

from .. import expr
from ..errors import Errors, Loc, did_you_mean
from ..yamlnode import Node, load_file
from .values import as_number

DESIGNS = ("grid", "random", "lhs")
_NAME = re.compile(r"^[a-z_][a-z0-9_]*$")
_TOP_KEYS = ("base", "firmware", "args", "max_time", "design", "samples", "seed",
             "parameters", "derived", "constraints")
_PARAM_KINDS = ("values", "range", "uniform")


@dataclass
class Parameter:
    name: str
    patterns: List[str]           # --set key patterns (wildcards, {a,b})
    loc: Loc
    values: Optional[List[Any]] = None   # discrete: `values` or an expanded `range`
    uniform: Optional[List[float]] = None  # continuous [low, high]
    integer: bool = False          # a uniform whose ends are integers (or have units)
    expr: Optional[str] = None     # derived parameters


@dataclass
class Spec:
    file: str
    base: str
    firmware: str
    args: List[str]
    max_time: str
    design: str
    samples: int
    seed: int
    parameters: List[Parameter]
    derived: List[Parameter]
    constraints: List[str] = field(default_factory=list)
    constraint_locs: List[Loc] = field(default_factory=list)


def load_spec(path: str) -> Spec:
    """Raises GenError with every problem found."""
    root = load_file(path)
    errors = Errors()
    if root.kind != "map":
        errors.add(root.loc, "", "a sweep spec is a map (base, firmware, args, parameters, ...)")
        errors.raise_if_any()
    for key in root.value:
        if key not in _TOP_KEYS:
            errors.add(root.key_loc(key), key, f"unknown key '{key}'{did_you_mean(key, _TOP_KEYS)}")
    here = os.path.dirname(path)
    spec = Spec(
        file=path,
        base=_path(root, "base", here, errors),
        firmware=_path(root, "firmware", here, errors),
        args=_args(root.get("args"), errors),
        max_time=str(_scalar(root, "max_time", "10s", (str,), errors)),
        design=_enum(root, "design", errors),
        samples=_int(root, "samples", 10, 1, errors),
        seed=_int(root, "seed", 0, 0, errors),
        parameters=[], derived=[])
    spec.parameters = _parameters(root.get("parameters"), "parameters", errors, spec.design)
    spec.derived = _parameters(root.get("derived"), "derived", errors, spec.design)
    if root.get("parameters") is None:
        errors.add(root.loc, "parameters", "missing required key 'parameters'")
    _check_names(spec, errors)
    _constraints(root.get("constraints"), spec, errors)
    errors.raise_if_any()
    return spec


def _path(root: Node, key: str, here: str, errors: Errors) -> str:
    node = root.get(key)
    if node is None:
        errors.add(root.loc, key, f"missing required key '{key}'")
        return ""
    if node.kind != "scalar" or not isinstance(node.value, str) or not node.value:
        errors.add(node.loc, key, "expected a file path")
        return ""
    full = os.path.normpath(os.path.join(here, os.path.expanduser(node.value)))
    if not os.path.isfile(full):
        errors.add(node.loc, key, f"no such file: {full}")
    return os.path.abspath(full)


def _scalar(root: Node, key: str, default: Any, types: tuple, errors: Errors) -> Any:
    node = root.get(key)
    if node is None:
        return default
    if node.kind != "scalar" or isinstance(node.value, bool) or not isinstance(node.value, types):
        errors.add(node.loc, key, f"expected {'a duration such as 1s' if str in types else 'an integer'}")
        return default
    return node.value


def _int(root: Node, key: str, default: int, minimum: int, errors: Errors) -> int:
    value = _scalar(root, key, default, (int,), errors)
    if value < minimum:
        errors.add(root.get(key).loc, key, f"must be at least {minimum}, got {value}")
    return value


def _enum(root: Node, key: str, errors: Errors) -> str:
    node = root.get(key)
    if node is None:
        return "grid"
    if node.kind != "scalar" or node.value not in DESIGNS:
        got = node.value if node.kind == "scalar" else node.kind
        errors.add(node.loc, key, f"expected one of {', '.join(DESIGNS)}, got '{got}'"
                                  f"{did_you_mean(str(got), DESIGNS)}")
        return "grid"
    return node.value


def _args(node: Optional[Node], errors: Errors) -> List[str]:
    if node is None:
        return []
    if node.kind != "list" or any(n.kind != "scalar" or n.value is None for n in node.value):
        errors.add(node.loc, "args", "expected a list of the firmware's arguments")
        return []
    return [str(n.value) for n in node.value]


def _parameters(node: Optional[Node], section: str, errors: Errors, design: str) -> List[Parameter]:
    if node is None:
        return []
    if node.kind != "map":
        errors.add(node.loc, section, "expected a map of name: {set: KEY, ...}")
        return []
    out = []
    for name, child in node.value.items():
        path = f"{section}.{name}"
        if not _NAME.match(name):
            errors.add(node.key_loc(name), path, f"name '{name}' must be a lower_case identifier "
                                                 "(expressions use it)")
            continue
        if child.kind != "map":
            errors.add(child.loc, path, "expected a map with 'set' and "
                                        + ("'expr'" if section == "derived" else "'values', 'range' or 'uniform'"))
            continue
        param = _parameter(name, child, path, section == "derived", design, errors)
        if param is not None:
            out.append(param)
    return out


def _parameter(name: str, node: Node, path: str, derived: bool, design: str,
               errors: Errors) -> Optional[Parameter]:
    allowed = ("set", "expr") if derived else ("set",) + _PARAM_KINDS
    for key in node.value:
        if key not in allowed:
            errors.add(node.key_loc(key), f"{path}.{key}", f"unknown key '{key}'{did_you_mean(key, allowed)}")
    param = Parameter(name, _patterns(node, path, errors), node.loc)
    if derived:
        param.expr = _expression(node.get("expr"), f"{path}.expr", node, errors)
        return param
    given = [k for k in _PARAM_KINDS if k in node.value]
    if len(given) != 1:
        errors.add(node.loc, path, "give exactly one of values, range, uniform")
        return None
    kind = given[0]
    value = node.value[kind]
    if kind == "values":
        param.values = _values(value, f"{path}.values", errors)
    elif kind == "range":
        param.values = _range(value, f"{path}.range", errors)
    else:
        _uniform(param, value, f"{path}.uniform", design, errors)
    return param


def _patterns(node: Node, path: str, errors: Errors) -> List[str]:
    keys = node.get("set")
    if keys is None:
        errors.add(node.loc, f"{path}.set", "missing required key 'set' (the --set key path, wildcards allowed)")
        return []
    items = keys.value if keys.kind == "list" else [keys]
    if not items or any(n.kind != "scalar" or not isinstance(n.value, str) or not n.value for n in items):
        errors.add(keys.loc, f"{path}.set", "expected a key path such as components.*.clock, or a list of them")
        return []
    return [n.value for n in items]


def _values(node: Node, path: str, errors: Errors) -> Optional[List[Any]]:
    if node.kind != "list" or not node.value or any(n.kind != "scalar" or n.value is None for n in node.value):
        errors.add(node.loc, path, "expected a non-empty list of values")
        return None
    return [n.value for n in node.value]


def _range(node: Node, path: str, errors: Errors) -> Optional[List[Any]]:
    """{from, to, step (default 1)}, `to` included; units allowed (100MHz, 4KiB)."""
    if node.kind != "map" or "from" not in node.value or "to" not in node.value:
        errors.add(node.loc, path, "expected {from: A, to: B, step: S}")
        return None
    ends = {}
    for key in ("from", "to", "step"):
        child = node.get(key)
        if child is None:
            continue
        number = as_number(child.value) if child.kind == "scalar" else None
        if not isinstance(number, int):
            errors.add(child.loc, f"{path}.{key}", "expected an integer, or a quantity with a unit such as 100MHz")
            return None
        ends[key] = number
    step = ends.get("step", 1)
    if step <= 0 or ends["to"] < ends["from"]:
        errors.add(node.loc, path, f"need from <= to and step > 0, got {ends['from']}..{ends['to']} step {step}")
        return None
    count = (ends["to"] - ends["from"]) // step + 1
    if count > 100000:
        errors.add(node.loc, path, f"{count} values: too many for one parameter")
        return None
    return [ends["from"] + i * step for i in range(count)]


def _uniform(param: Parameter, node: Node, path: str, design: str, errors: Errors) -> None:
    if design == "grid":
        errors.add(node.loc, path, "a distribution needs design random or lhs (a grid needs values or range)")
    ends = [as_number(n.value) for n in node.value] if node.kind == "list" else []
    if len(ends) != 2 or any(not isinstance(e, (int, float)) for e in ends) or ends[0] > ends[1]:
        errors.add(node.loc, path, "expected [low, high] with low <= high (numbers or quantities such as 100MHz)")
        return
    param.uniform = [ends[0], ends[1]]
    param.integer = all(isinstance(e, int) for e in ends)


def _expression(node: Optional[Node], path: str, parent: Node, errors: Errors) -> Optional[str]:
    if node is None:
        errors.add(parent.loc, path, "missing required key 'expr'")
        return None
    text = str(node.value) if node.kind == "scalar" else ""
    try:
        expr.compile_expr(text)
    except expr.ExprError as exc:
        errors.add(node.loc, path, str(exc))
        return None
    return text


def _check_names(spec: Spec, errors: Errors) -> None:
    """Names unique; a derived expression reads parameters and earlier derived values only."""
    known = set(expr.FUNCTIONS)
    for p in spec.parameters + spec.derived:
        if p.name in known:
            errors.add(p.loc, p.name, f"'{p.name}' is defined twice (or is a function name)")
        if p.expr is not None:
            _check_expr_names(p.expr, known, p.loc, f"derived.{p.name}.expr", errors)
        known.add(p.name)


def _check_expr_names(text: str, known: set, loc: Loc, path: str, errors: Errors) -> None:
    for name in sorted(expr.names_in(text) - known - {"true", "false"}):
        errors.add(loc, path, f"unknown name '{name}'{did_you_mean(name, known - set(expr.FUNCTIONS))}")


def _constraints(node: Optional[Node], spec: Spec, errors: Errors) -> None:
    if node is None:
        return
    items = node.value if node.kind == "list" else [node]
    known = set(expr.FUNCTIONS) | {p.name for p in spec.parameters + spec.derived}
    for i, item in enumerate(items):
        path = f"constraints[{i}]"
        text = _expression(item, path, node, errors)
        if text is None:
            continue
        _check_expr_names(text, known, item.loc, path, errors)
        spec.constraints.append(text)
        spec.constraint_locs.append(item.loc)
