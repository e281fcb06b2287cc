"""Typed C++ model headers: what a SystemC model needs to know about its block type.

One header per catalog type, `stereovp/model/<type>.h`: the `Params` struct
(every parameter with its C++ type and catalog default, expression defaults
included), `from_config()` reading a resolved config entry, the stream-port
table, the line buffers, `latency()` and the resource formulas, all translated
from the catalog's expressions by gen.expr.to_cxx so that the C++ side computes
exactly what the validator computes.
"""
from __future__ import annotations

import os
from typing import Any, Dict, List, Optional

from .. import expr
from ..catalog import Block
from ..values import bound, convert
from .base import Generator, OutputDir

_UNSIGNED_TYPES = ("address", "size", "frequency", "transfer_rate", "time")
_INT32 = (-(1 << 31), (1 << 31) - 1)


def cxx_type(spec: Dict[str, Any]) -> str:
    kind = spec["type"]
    if kind == "int":
        lo, hi = bound(spec, "min"), bound(spec, "max")
        fits = lo is not None and hi is not None and _INT32[0] <= lo and hi <= _INT32[1]
        return "int" if fits else "std::int64_t"
    if kind in _UNSIGNED_TYPES:
        return "std::uint64_t"
    if kind == "irq":
        return "unsigned"
    if kind == "float":
        return "double"
    if kind == "bool":
        return "bool"
    return "std::string"


def _literal(spec: Dict[str, Any], value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        escaped = value.replace("\\", "\\\\").replace('"', '\\"')
        return f'"{escaped}"'
    if isinstance(value, float):
        return repr(value)
    if cxx_type(spec) == "std::uint64_t":
        return f"{value}ull"
    return str(value)


def member(name: str, spec: Dict[str, Any]) -> Dict[str, Any]:
    ctype = cxx_type(spec)
    unit = {"frequency": "Hz", "time": "ps", "size": "bytes", "transfer_rate": "transfers/s"}.get(spec["type"])
    doc = spec.get("description", "")
    if unit:
        doc = f"{doc} [{unit}]" if doc else f"[{unit}]"
    if spec["type"] == "enum":
        doc = f"{doc} (one of {', '.join(str(v) for v in spec['values'])})"
    derived = None
    if "default_expr" in spec:
        init = f"static_cast<{ctype}>({expr.to_cxx(spec['default_expr'], str)})"
        derived = f"static_cast<{ctype}>({expr.to_cxx(spec['default_expr'], _p)})"
    elif "default" in spec:
        init = _literal(spec, convert(spec, spec["default"]))
    else:
        init = None
    optional = init is None and not spec.get("required")
    return {"name": name, "type": f"std::optional<{ctype}>" if optional else ctype,
            "value_type": ctype, "init": init, "optional": optional, "doc": doc, "derived": derived}


def _p(name: str) -> str:
    return f"p.{name}"


def header_model(block: Block) -> Dict[str, Any]:
    params = [member(n, block.params[n]) for n in block.default_order()]
    ports = [{"name": s.name, "dir": s.direction, "width": expr.to_cxx(s.width, _p)} for s in block.streams]
    buffers = [{"name": lb.name, "rows": expr.to_cxx(lb.rows, _p), "depth": expr.to_cxx(lb.depth, _p),
                "bits": expr.to_cxx(lb.bits, _p), "count": expr.to_cxx(lb.count, _p)} for lb in block.line_buffers]
    formulas = {k: expr.to_cxx(v, _p) for k, v in block.formulas.items()}
    wg = block.window_generator
    hls = block.kind == "hls"
    return {"block": block, "params": params, "ports": ports, "buffers": buffers, "formulas": formulas,
            "hls": hls, "window": expr.to_cxx(wg["size"], _p) if wg else None,
            "latency": expr.to_cxx(block.latency or 1, _p) if hls else None,
            "regs": [block.namespace(w) for w in block.register_windows()]}


class CxxModel(Generator):
    """cxx/stereovp/model/<type>.h for every catalog type."""

    def generate(self, config: Optional[Dict[str, Any]], out: OutputDir) -> None:
        for block in self.catalog:
            text = self.render("cxx_model.h.j2", source=os.path.relpath(block.file), **header_model(block))
            out.write(f"stereovp/model/{block.type}.h", text)
