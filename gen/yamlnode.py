"""YAML loading that keeps file:line:col for every node.

PyYAML's compose API yields nodes with start marks; we convert them to our own
small immutable-ish tree (Node) so that validation can point at any key or
value, and so that --set overrides can be spliced in with their own location.
"""
from __future__ import annotations

import codecs
import os
import stat
from typing import Any, Dict, Optional

import yaml

from .errors import Diagnostic, GenError, Loc
from .units import describe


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


# Bounds that keep hostile input from exhausting the validator: a config is a
# few hundred values, so these are far beyond any real one.
MAX_FILE_BYTES = 16 << 20
MAX_DEPTH = 64
MAX_VALUES = 20_000

# Tags whose values the config can hold; anything else PyYAML would construct
# (timestamps, binary, sets) is either plain text that happens to look like one,
# or an explicit tag the schema has no use for.
_CORE_TAGS = {f"tag:yaml.org,2002:{t}" for t in ("null", "bool", "int", "float", "str")}


def _loc(mark: Any, file: str) -> Loc:
    return Loc(file, mark.line + 1, mark.column + 1)


def _text_loc(text: str, index: int, file: str) -> Loc:
    line = text.count("\n", 0, index) + 1
    return Loc(file, line, index - (text.rfind("\n", 0, index) + 1) + 1)


def _short_tag(tag: str) -> str:
    return tag.replace("tag:yaml.org,2002:", "!!")


class _Converter:
    def __init__(self, file: str):
        self.file = file
        self.constructor = yaml.SafeLoader("")  # only used to construct scalars
        self.values = 0
        self.open: set = set()   # ids of the collections being converted (alias cycles)

    def convert(self, node: yaml.Node) -> Node:
        loc = _loc(node.start_mark, self.file)
        self.values += 1
        if self.values > MAX_VALUES:
            raise GenError([Diagnostic(loc, "", f"the document expands to more than {MAX_VALUES} values "
                                       "(an alias expansion bomb?)")])
        if isinstance(node, yaml.ScalarNode):
            return Node("scalar", self.scalar(node, loc), loc)
        if id(node) in self.open:
            raise GenError([Diagnostic(loc, "", "recursive alias: this node contains an alias to itself")])
        self.open.add(id(node))
        try:
            if isinstance(node, yaml.MappingNode):
                return self._map(node, loc)
            return Node("list", [self.convert(n) for n in node.value], loc)
        finally:
            self.open.discard(id(node))

    def scalar(self, node: yaml.ScalarNode, loc: Loc) -> Any:
        implicit = self.constructor.resolve(yaml.ScalarNode, node.value, (True, False))
        if node.tag not in _CORE_TAGS:
            if node.tag == implicit and node.style is None:
                return node.value    # plain text that reads as a date: keep the text
            raise GenError([Diagnostic(loc, "", f"unsupported tag {_short_tag(node.tag)} "
                                       "(values are numbers, true/false, text or null)")])
        try:
            return self.constructor.construct_object(node)
        # IndexError: PyYAML's int and float constructors index the text, e.g. of `!!int ''`.
        except (ValueError, KeyError, TypeError, AttributeError, IndexError,
                yaml.constructor.ConstructorError):
            raise GenError([Diagnostic(loc, "", f"{describe(node.value)} is not a valid {_short_tag(node.tag)}")]) from None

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


class _BoundedLoader(yaml.SafeLoader):
    """PyYAML composes recursively: stop at MAX_DEPTH before Python's stack runs out."""

    def __init__(self, stream: str, file: str):
        super().__init__(stream)
        self.file, self.depth = file, 0

    def compose_node(self, parent: Any, index: Any) -> Any:
        if self.check_event(yaml.MappingStartEvent, yaml.SequenceStartEvent):
            self.depth += 1
            if self.depth > MAX_DEPTH:
                raise GenError([Diagnostic(_loc(self.peek_event().start_mark, self.file), "",
                                           f"nesting deeper than {MAX_DEPTH} levels")])
            try:
                return super().compose_node(parent, index)
            finally:
                self.depth -= 1
        return super().compose_node(parent, index)


def _compose(text: str, file: str) -> Optional[yaml.Node]:
    loader = _BoundedLoader(text, file)
    try:
        return loader.get_single_node()
    finally:
        loader.dispose()


def load_text(text: str, file: str) -> Node:
    """Parse YAML text; syntax errors become a GenError with file:line:col."""
    try:
        root = _compose(text, file)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        loc = _loc(mark, file) if mark else Loc(file, 1, 1)
        problem = exc.problem or exc.context or "invalid YAML"
        raise GenError([Diagnostic(loc, "", f"YAML syntax error: {problem}")]) from None
    except yaml.reader.ReaderError as exc:
        hint = " (UTF-16 without a byte order mark?)" if exc.character == 0 else ""
        raise GenError([Diagnostic(_text_loc(text, exc.position, file), "",
                                   f"YAML error: character #x{exc.character:04x} is not allowed{hint}")]) from None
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


# Byte order marks YAML allows (YAML 1.2, 5.2), longest first.
_BOMS = ((codecs.BOM_UTF32_LE, "utf-32"), (codecs.BOM_UTF32_BE, "utf-32"),
         (codecs.BOM_UTF16_LE, "utf-16"), (codecs.BOM_UTF16_BE, "utf-16"), (codecs.BOM_UTF8, "utf-8-sig"))


def decode(data: bytes, file: str) -> str:
    """YAML text in UTF-8, or UTF-16/32 with a byte order mark; GenError at the first bad byte."""
    encoding = next((enc for bom, enc in _BOMS if data.startswith(bom)), "utf-8")
    try:
        return data.decode(encoding)
    except UnicodeDecodeError as exc:
        if encoding != "utf-8":
            raise GenError([Diagnostic(Loc(file, 1, 1), "", f"not valid {encoding.upper()} text "
                                       f"(byte {exc.start})")]) from None
        good = data[:exc.start].decode("utf-8")
        raise GenError([Diagnostic(_text_loc(good, len(good), file), "",
                                   f"not valid UTF-8 (byte 0x{data[exc.start]:02x}); a config is UTF-8 text")]) from None


def load_file(path: str, display: Optional[str] = None) -> Node:
    name = display or path
    try:
        info = os.stat(path)
        if stat.S_ISDIR(info.st_mode):
            raise GenError([Diagnostic(Loc(name, 1, 1), "", "cannot read file: is a directory")])
        # A device such as /dev/zero never ends; a FIFO blocks: only regular files are read.
        if not stat.S_ISREG(info.st_mode):
            raise GenError([Diagnostic(Loc(name, 1, 1), "", "cannot read file: not a regular file")])
        if info.st_size > MAX_FILE_BYTES:
            raise GenError([Diagnostic(Loc(name, 1, 1), "", f"cannot read file: {info.st_size} bytes, "
                                       f"more than the {MAX_FILE_BYTES} a config may have")])
        with open(path, "rb") as fh:
            data = fh.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise GenError([Diagnostic(Loc(name, 1, 1), "", f"cannot read file: {exc.strerror}")]) from None
    return load_text(decode(data, name), name)
