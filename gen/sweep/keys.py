"""--set key patterns expanded against the resolved base config.

`components.*.clock` names every component that has a clock (defaults count:
the resolved config holds them), `components.{mean_left,mean_right}.ii` the
two named ones, `streams.*.depth` every stream; `?` and `[...]` as in shell
globs.  A pattern must name at least one scalar value of the base config.
"""
from __future__ import annotations

import fnmatch
import re
from typing import Any, Dict, List

_BRACES = re.compile(r"\{([^{}]*)\}")


def expand_braces(pattern: str) -> List[str]:
    """'a.{b,c}.d' -> ['a.b.d', 'a.c.d'] (nested and repeated groups too)."""
    m = _BRACES.search(pattern)
    if not m:
        return [pattern]
    out: List[str] = []
    for alt in m.group(1).split(","):
        out.extend(expand_braces(pattern[:m.start()] + alt.strip() + pattern[m.end():]))
    return out


def config_tree(resolved: Dict[str, Any]) -> Dict[str, Any]:
    """The resolved config as the --set paths see it: components by name, no `_loc`."""
    def clean(value: Any) -> Any:
        if isinstance(value, dict):
            return {k: clean(v) for k, v in value.items() if not k.startswith("_")}
        if isinstance(value, list):
            return [clean(v) for v in value]
        return value
    tree = clean(resolved)
    tree["components"] = {c["name"]: {k: v for k, v in c.items() if k != "name"}
                          for c in tree.get("components", [])}
    return tree


def expand(pattern: str, tree: Dict[str, Any]) -> List[str]:
    """Every scalar key path the pattern names, in config order, without repeats.

    Raises KeyError naming the first alternative of a {a,b} group that names nothing."""
    found: List[str] = []
    for alt, segments in _alternatives(pattern):
        matched = _walk(tree, segments, [])
        if not matched:
            raise KeyError(alt)
        found += [k for k in matched if k not in found]
    return found


def _alternatives(pattern: str) -> List[Any]:
    """(what to name in a message, segments) for each brace alternative."""
    m = _BRACES.search(pattern)
    names = [a.strip() for a in m.group(1).split(",")] if m else []
    expanded = expand_braces(pattern)
    if len(names) == len(expanded):
        return [(n, e.split(".")) for n, e in zip(names, expanded)]
    return [(e, e.split(".")) for e in expanded]


def _walk(node: Any, segments: List[str], prefix: List[str]) -> List[str]:
    if not segments:
        return [] if isinstance(node, (dict, list)) else [".".join(prefix)]
    head, rest = segments[0], segments[1:]
    if isinstance(node, dict):
        children = [(k, v) for k, v in node.items()]
    elif isinstance(node, list):
        children = [(str(i), v) for i, v in enumerate(node)]
    else:
        return []
    out: List[str] = []
    for name, child in children:
        if fnmatch.fnmatchcase(name, head):
            out.extend(_walk(child, rest, prefix + [name]))
    return out
