"""--set KEY.PATH=VALUE: splice override values into the config Node tree.

An override becomes a scalar Node located at ``--set KEY.PATH=VALUE:1:COL`` and
is then validated with the file, so a bad value gets exactly the message the
same value in the file would get.
"""
from __future__ import annotations

import re
from typing import Any, Dict, List, Optional

from ..errors import Errors, GenError, Loc, did_you_mean
from ..yamlnode import Node, load_text

_SEGMENT = re.compile(r"([^.\[\]]+)|\[(\d+)\]")


def split_path(path: str) -> Optional[List[Any]]:
    """'streams[0].depth' or 'streams.0.depth' -> ['streams', 0, 'depth']."""
    parts: List[Any] = []
    for piece in path.split("."):
        if piece == "":
            return None
        pos = 0
        for m in _SEGMENT.finditer(piece):
            if m.start() != pos:
                return None
            pos = m.end()
            parts.append(int(m.group(2)) if m.group(2) else (int(m.group(1)) if m.group(1).isdigit() else m.group(1)))
        if pos != len(piece):
            return None
    return parts


def parse_value(text: str) -> Any:
    """The value as YAML would read it in the file (0x10 -> int, 800MHz -> str).

    Read by the same bounded loader as files; anything that is not a plain
    scalar (a list, a bad tag, a nesting bomb) stays text, which the schema
    then rejects with its usual message.
    """
    try:
        node = load_text(text, "--set")
    except GenError:
        return text
    return node.value if node.kind == "scalar" else text


def apply(root: Node, sets: List[str], schema: Dict[str, Any], errors: Errors) -> None:
    for arg in sets:
        _apply_one(root, arg, schema, errors)


def _apply_one(root: Node, arg: str, schema: Dict[str, Any], errors: Errors) -> None:
    file = f"--set {arg}"
    key_loc = Loc(file, 1, 1)
    if "=" not in arg:
        errors.add(key_loc, arg, "expected KEY.PATH=VALUE")
        return
    path, text = arg.split("=", 1)
    parts = split_path(path)
    if not parts:
        errors.add(key_loc, path, "malformed key path")
        return
    value_loc = Loc(file, 1, len(path) + 2)
    node, spec = root, schema
    for i, seg in enumerate(parts):
        last = i == len(parts) - 1
        shown = path if last else ".".join(str(p) for p in parts[: i + 1])
        if node.kind == "list":
            if not isinstance(seg, int) or not 0 <= seg < len(node.value):
                errors.add(key_loc, shown, f"no element {seg} in a list of {len(node.value)}")
                return
            if last:
                node.value[seg] = Node("scalar", parse_value(text), value_loc)
                return
            node, spec = node.value[seg], (spec or {}).get("item")
            continue
        if node.kind != "map":
            errors.add(key_loc, shown, "cannot set a key below a scalar value")
            return
        child = node.get(str(seg))
        if child is None and spec and spec.get("type") in ("map", "components") and not last:
            names = [k for k in node.value]
            errors.add(key_loc, shown, f"no entry '{seg}'{did_you_mean(str(seg), names)}")
            return
        if last:
            node.value[str(seg)] = Node("scalar", parse_value(text), value_loc)
            node.key_locs[str(seg)] = key_loc
            return
        if child is None:
            child = Node("map", {}, key_loc)
            node.value[str(seg)] = child
            node.key_locs[str(seg)] = key_loc
        node, spec = child, _sub_spec(spec, str(seg))


def _sub_spec(spec: Optional[Dict[str, Any]], key: str) -> Optional[Dict[str, Any]]:
    if not spec:
        return None
    if spec.get("type") == "struct":
        return spec["keys"].get(key)
    if spec.get("type") == "map":
        return spec.get("value")
    return None   # inside a component: its catalog entry decides, during validation
