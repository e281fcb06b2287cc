"""Walks a config Node tree against gen/schema/soc.yaml and the block catalog.

Produces the resolved tree (defaults filled, units resolved, `_loc` on every
map, components as a list) and a path -> location index that the cross checks
use to point at values.
"""
from __future__ import annotations

import functools
import os
import re
from typing import Any, Dict, Optional

from .. import expr
from ..catalog import Block, Catalog
from ..errors import Errors, Loc, did_you_mean, join_path
from ..values import SCALAR_TYPES, check_value, expected_text
from ..yamlnode import Node, load_file

SCHEMA_FILE = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                           "schema", "soc.yaml")


@functools.lru_cache(maxsize=1)
def load_schema() -> Dict[str, Any]:
    """Parsed once per process (a sweep validates every point against it); read-only."""
    return load_file(SCHEMA_FILE, os.path.relpath(SCHEMA_FILE)).plain()


class Resolver:
    """One validation run; holds only this run's errors and location index."""

    def __init__(self, schema: Dict[str, Any], catalog: Catalog, errors: Errors):
        self.schema, self.catalog, self.errors = schema, catalog, errors
        self.locs: Dict[str, Loc] = {}

    def resolve(self, root: Node) -> Optional[Dict[str, Any]]:
        return self.node(self.schema, root, "")

    def node(self, spec: Dict[str, Any], node: Node, path: str) -> Any:
        kind = spec["type"]
        self.locs[path] = node.loc
        if kind in SCALAR_TYPES:
            return check_value(spec, node, path, self.errors)
        expected = "list" if kind == "list" else "map"
        if node.kind != expected:
            got = {"map": "a map", "list": "a list"}.get(node.kind, f"'{node.value}'")
            self.errors.add(node.loc, path, f"expected {expected_text(spec)}, got {got}")
            return None
        if kind == "struct":
            return self.struct(spec, node, path)
        if kind == "map":
            return self.named_map(spec, node, path)
        if kind == "list":
            return [self.node(spec["item"], item, join_path(path, i)) for i, item in enumerate(node.value)]
        if kind == "components":
            return self.components(spec, node, path)
        raise AssertionError(f"schema: unknown type {kind}")

    def struct(self, spec: Dict[str, Any], node: Node, path: str) -> Dict[str, Any]:
        keys = spec["keys"]
        out: Dict[str, Any] = {}
        for key, child in node.value.items():
            if key not in keys:
                self.errors.add(node.key_loc(key), join_path(path, key),
                                f"unknown key '{key}'{did_you_mean(key, keys)}")
        for key, sub in keys.items():
            child = node.get(key)
            kpath = join_path(path, key)
            if child is None:
                out[key] = self.missing(sub, node, kpath, key)
            else:
                out[key] = self.node(sub, child, kpath)
        out["_loc"] = str(node.loc)
        return out

    def missing(self, spec: Dict[str, Any], parent: Node, path: str, key: str) -> Any:
        """Default of an absent key; containers are resolved from an empty node."""
        if spec.get("required"):
            self.errors.add(parent.loc, path, f"missing required key '{key}'")
            return None
        if spec["type"] in ("struct", "map", "components"):
            return self.node(spec, Node("map", {}, parent.loc), path)
        if spec["type"] == "list":
            return []
        if "default" not in spec:
            return None
        return check_value(spec, Node("scalar", spec["default"], parent.loc), path, self.errors)

    def named_map(self, spec: Dict[str, Any], node: Node, path: str) -> Dict[str, Any]:
        out: Dict[str, Any] = {}
        for name, child in node.value.items():
            npath = join_path(path, name)
            if not self.good_name(spec, name, node.key_loc(name), npath):
                continue
            out[name] = self.node(spec["value"], child, npath)
        out["_loc"] = str(node.loc)
        return out

    def good_name(self, spec: Dict[str, Any], name: str, loc: Loc, path: str) -> bool:
        pattern = spec.get("name_pattern")
        if pattern and not re.match(pattern, name):
            self.errors.add(loc, path, f"name '{name}' must be a lower_case identifier")
            return False
        return True

    # -- components ---------------------------------------------------------
    def components(self, spec: Dict[str, Any], node: Node, path: str) -> list:
        result = []
        for name, child in node.value.items():
            cpath = join_path(path, name)
            self.locs[cpath] = child.loc
            if not self.good_name(spec, name, node.key_loc(name), cpath):
                continue
            if child.kind != "map":
                self.errors.add(child.loc, cpath, "expected a map with a 'type' key")
                continue
            comp = self.component(name, child, cpath)
            if comp is not None:
                result.append(comp)
        return result

    def component(self, name: str, node: Node, path: str) -> Optional[Dict[str, Any]]:
        type_node = node.get("type")
        if type_node is None:
            self.errors.add(node.loc, join_path(path, "type"), "missing required key 'type'")
            return None
        self.locs[join_path(path, "type")] = type_node.loc
        block = self.catalog.get(type_node.value) if isinstance(type_node.value, str) else None
        if block is None:
            names = [b.type for b in self.catalog]
            self.errors.add(type_node.loc, join_path(path, "type"),
                            f"unknown component type '{type_node.value}'{did_you_mean(str(type_node.value), names)}")
            return None
        allowed = ["type"] + list(block.params)
        for key in node.value:
            if key not in allowed:
                self.errors.add(node.key_loc(key), join_path(path, key),
                                f"unknown key '{key}' for type {block.type}{did_you_mean(key, allowed)}")
        params = self.params(block, node, path)
        if params is None:
            return None
        if params.get("implementation") == "rtl" and not self.rtl_ok(block, node, path):
            return None
        return self.describe(name, block, params, node)

    def rtl_ok(self, block: Block, node: Node, path: str) -> bool:
        """`implementation: rtl` runs the generated RTL: only a real datapath is worth running."""
        if block.rtl_datapath:
            return True
        real = sorted(b.type for b in self.catalog if b.kind == "hls" and b.rtl_datapath)
        self.errors.add(node.get("implementation").loc, join_path(path, "implementation"),
                        f"type {block.type} has no RTL datapath (only the placeholder core), so it cannot "
                        f"run as rtl; types with one: {', '.join(real)}")
        return False

    def params(self, block: Block, node: Node, path: str) -> Optional[Dict[str, Any]]:
        values: Dict[str, Any] = {}
        before = len(self.errors.items)
        for pname, pspec in block.params.items():
            ppath = join_path(path, pname)
            child = node.get(pname)
            if child is not None:
                self.locs[ppath] = child.loc
                values[pname] = check_value(pspec, child, ppath, self.errors)
            elif pspec.get("required"):
                self.errors.add(node.loc, ppath, f"missing required key '{pname}'")
            elif "default" in pspec:
                values[pname] = check_value(pspec, Node("scalar", pspec["default"], node.loc), ppath, self.errors)
            else:
                values[pname] = None
        if len(self.errors.items) != before:
            return None
        for pname in block.default_order():   # an expression default sees what it reads
            pspec = block.params[pname]
            if "default_expr" in pspec and node.get(pname) is None:
                value = expr.evaluate(pspec["default_expr"], values)
                values[pname] = value
                self.range_check(pspec, value, node.loc, join_path(path, pname))
        for check in block.checks:
            if not expr.evaluate(check["expr"], values):
                key = check["key"]
                loc = node.get(key).loc if node.get(key) is not None else node.loc
                self.errors.add(loc, join_path(path, key), format_message(check["message"], values))
        return values if len(self.errors.items) == before else None

    def range_check(self, spec: Dict[str, Any], value: Any, loc: Loc, path: str) -> None:
        check_value(spec, Node("scalar", value, loc), path, self.errors)

    def describe(self, name: str, block: Block, params: Dict[str, Any], node: Node) -> Dict[str, Any]:
        """The resolved component; derived maps carry the component's location too."""
        loc = str(node.loc)
        regions = []
        for w in block.windows:
            size = params[w.size] if isinstance(w.size, str) else w.size
            regions.append({"name": w.name, "base": params[w.base_param], "size": size,
                            "base_key": w.base_param, "registers": bool(w.registers), "_loc": loc})
        irqs = {iname: params[p] for iname, p in block.interrupts if params.get(p) is not None}
        irqs["_loc"] = loc
        ports: Dict[str, Any] = {}
        for s in block.streams:
            width = int(expr.evaluate(s.width, params))
            port: Dict[str, Any] = {"dir": s.direction, "width": width, "_loc": loc}
            if s.carries:
                port["carries"] = {k: expr.evaluate(v, params) for k, v in s.carries}
            if s.max_value is not None:
                top = int(expr.evaluate(s.max_value, params))
                if top >= 1 << width:
                    self.errors.add(node.loc, f"components.{name}",
                                    f"port {s.name} carries values up to {top}, more than its {width} bits hold")
            ports[s.name] = port
        ports["_loc"] = loc
        out = {"name": name, "type": block.type, "kind": block.kind, **params,
               "regions": regions, "irqs": irqs, "stream_ports": ports, "_loc": loc}
        if params.get("implementation") == "rtl":
            # What picks the Verilated model: it was built with exactly these.
            out["rtl_params"] = dict(block.verilog_params(params))
        return out


def format_message(template: str, values: Dict[str, Any]) -> str:
    """Catalog check messages embed expressions in braces: '{window * window - 1} bits'."""
    return re.sub(r"\{([^{}]+)\}", lambda m: str(expr.evaluate(m.group(1), values)), template)
