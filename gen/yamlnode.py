"""YAML loading that keeps file:line:col for every node.

PyYAML's compose API yields nodes with start marks; we convert them to our own
small immutable-ish tree (Node) so that validation can point at any key or
value, and so that --set overrides can be spliced in with their own location.
"""
from __future__ import annotations

from typing import Any, Dict, List, Optional, Tuple, Union

import yaml

from .errors import Diagnostic, GenError, Loc


class Node:
    """A YAML node: kind is 'map', 'list' or 'scalar'.

    For maps, ``value`` is a dict name -> Node (insertion ordered) and
    ``key_locs`` holds the location of every key.  Scalars hold the Python value
    PyYAML's safe constructor gives (int, float, bool, str or None).
    """

    __slots__ = ("kind", "value", "loc", "key_locs")

    def __init__(self, kind: str, value: Any, loc: Loc,
                 key_locs: Optional[Dict[str, Loc]] = None):
        self.kind = kind
        self.value = value
        self.loc = loc
        self.key_locs = key_locs if key_locs is not None else {}

    def get(self, key: str) -> Optional["Node"]:
        return self.value.get(key) if self.kind == "map" else None

    def key_loc(self, key: str) -> Loc:
        return self.key_locs.get(key, self.loc)

    def plain(self) -> Any:
        """The node as plain Python data (no locations)."""
        if self.kind == "map":
            return {k: v.plain() for k, v in self.value.items()}
        if self.kind == "list":
            return [v.plain() for v in self.value]
        return self.value

    def __repr__(self) -> str:
        return f"Node({self.kind}, {self.value!r}, {self.loc})"


def _loc(mark: Any, file: str) -> Loc:
    return Loc(file, mark.line + 1, mark.column + 1)


class _Converter:
    def __init__(self, file: str):
        self.file = file
        self.constructor = yaml.SafeLoader("")  # only used to construct scalars

    def convert(self, node: yaml.Node) -> Node:
        loc = _loc(node.start_mark, self.file)
        if isinstance(node, yaml.MappingNode):
            return self._map(node, loc)
        if isinstance(node, yaml.SequenceNode):
            return Node("list", [self.convert(n) for n in node.value], loc)
        value = self.constructor.construct_object(node)
        return Node("scalar", value, loc)

    def _map(self, node: yaml.MappingNode, loc: Loc) -> Node:
        items: Dict[str, Node] = {}
        key_locs: Dict[str, Loc] = {}
        for key_node, value_node in node.value:
            key_loc = _loc(key_node.start_mark, self.file)
            if not isinstance(key_node, yaml.ScalarNode):
                raise GenError([Diagnostic(key_loc, "", "mapping keys must be plain names")])
            key = str(key_node.value)
            if key in items:
                raise GenError([Diagnostic(key_loc, key, f"duplicate key '{key}'")])
            items[key] = self.convert(value_node)
            key_locs[key] = key_loc
        return Node("map", items, loc, key_locs)


def load_text(text: str, file: str) -> Node:
    """Parse YAML text; syntax errors become a GenError with file:line:col."""
    try:
        root = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        loc = _loc(mark, file) if mark else Loc(file, 1, 1)
        problem = exc.problem or exc.context or "invalid YAML"
        raise GenError([Diagnostic(loc, "", f"YAML syntax error: {problem}")]) from None
    except yaml.YAMLError as exc:
        raise GenError([Diagnostic(Loc(file, 1, 1), "", f"YAML error: {exc}")]) from None
    if root is None:
        return Node("map", {}, Loc(file, 1, 1))
    try:
        return _Converter(file).convert(root)
    except yaml.constructor.ConstructorError as exc:
        mark = exc.problem_mark
        loc = _loc(mark, file) if mark else Loc(file, 1, 1)
        raise GenError([Diagnostic(loc, "", f"YAML error: {exc.problem}")]) from None


def load_file(path: str, display: Optional[str] = None) -> Node:
    name = display or path
    try:
        with open(path, encoding="utf-8") as fh:
            text = fh.read()
    except OSError as exc:
        raise GenError([Diagnostic(Loc(name, 1, 1), "", f"cannot read file: {exc.strerror}")]) from None
    return load_text(text, name)
