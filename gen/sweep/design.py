"""A spec's points: the design (grid, random, Latin hypercube), derived values,
constraints and the --set list of each point."""
from __future__ import annotations

import hashlib
import itertools
import json
import random
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Tuple

from .. import expr
from ..config import load_config
from ..errors import Errors
from . import keys
from .spec import Parameter, Spec
from .values import env_value, set_text


@dataclass
class Point:
    index: int
    params: Dict[str, Any]          # name -> value as given (derived ones computed)
    sets: List[str]                 # KEY.PATH=VALUE for the validator and the run
    error: Optional[str] = None     # a derived value that cannot be computed
    id: str = ""


@dataclass
class Design:
    points: List[Point]
    dropped: int = 0                # by the constraints
    duplicates: int = 0             # random draws that repeated a point
    keys: Dict[str, List[str]] = field(default_factory=dict)


def build(spec: Spec, catalog: Any = None) -> Design:
    """Raises GenError for a base config that does not validate or a pattern that names nothing."""
    tree = keys.config_tree(load_config(spec.base, catalog=catalog))
    errors = Errors()
    expanded: Dict[str, List[str]] = {}
    for p in spec.parameters + spec.derived:
        expanded[p.name] = []
        for pattern in p.patterns:
            try:
                found = keys.expand(pattern, tree)
            except KeyError as exc:
                what = f"'{pattern}'" if exc.args[0] == pattern else f"'{exc.args[0]}' in '{pattern}'"
                errors.add(p.loc, f"parameters.{p.name}" if p.expr is None else f"derived.{p.name}",
                           f"{what} names no value of the base config {spec.base}")
                continue
            expanded[p.name] += [k for k in found if k not in expanded[p.name]]
    errors.raise_if_any()
    design = Design([], keys=expanded)
    seen = set()
    for raw in _assignments(spec):
        point = _point(spec, raw, expanded)
        if point is None:
            design.dropped += 1
            continue
        point.id = point_id(spec, point.sets)
        if point.id in seen:
            design.duplicates += 1
            continue
        seen.add(point.id)
        point.index = len(design.points)
        design.points.append(point)
    return design


def point_id(spec: Spec, sets: List[str]) -> str:
    """What the run depends on, hashed: the key of a point's results for resume."""
    what = {"base": spec.base, "firmware": spec.firmware, "args": spec.args,
            "max_time": spec.max_time, "sets": sets}
    return hashlib.sha256(json.dumps(what, sort_keys=True).encode()).hexdigest()[:16]


def _assignments(spec: Spec) -> List[Dict[str, Any]]:
    params = spec.parameters
    if spec.design == "grid":
        return [dict(zip([p.name for p in params], combo))
                for combo in itertools.product(*[p.values for p in params])]
    rng = random.Random(spec.seed)
    if spec.design == "random":
        return [{p.name: _draw(p, rng.random()) for p in params} for _ in range(spec.samples)]
    # Latin hypercube: each parameter's range cut into `samples` strata, each used once.
    n = spec.samples
    columns = {}
    for p in params:
        strata = list(range(n))
        rng.shuffle(strata)
        columns[p.name] = [_draw(p, (s + rng.random()) / n) for s in strata]
    return [{p.name: columns[p.name][i] for p in params} for i in range(n)]


def _draw(p: Parameter, u: float) -> Any:
    """The parameter's value at quantile u in [0, 1)."""
    if p.values is not None:
        return p.values[min(len(p.values) - 1, int(u * len(p.values)))]
    low, high = p.uniform
    value = low + u * (high - low)
    return int(round(value)) if p.integer else value


def _point(spec: Spec, raw: Dict[str, Any], expanded: Dict[str, List[str]]) -> Optional[Point]:
    """None when a constraint drops it."""
    params = dict(raw)
    env = {name: env_value(v) for name, v in raw.items()}
    error = None
    try:
        for d in spec.derived:
            params[d.name] = env[d.name] = expr.evaluate(d.expr, env)
        for text in spec.constraints:
            if not expr.evaluate(text, env):
                return None
    except (expr.ExprError, ArithmeticError, TypeError) as exc:
        error = f"{spec.file}: cannot evaluate the point's expressions: {exc}"
    sets = [f"{key}={set_text(params[name])}"
            for name, paths in expanded.items() if name in params for key in paths]
    return Point(0, params, sets, error)


def describe(spec: Spec, design: Design) -> Tuple[int, str]:
    """(points, a note on what was left out)."""
    notes = []
    if design.dropped:
        notes.append(f"{design.dropped} dropped by the constraints")
    if design.duplicates:
        notes.append(f"{design.duplicates} repeated draws")
    return len(design.points), ", ".join(notes)
