"""Firmware header soc.h and linker MEMORY block (contract §4)."""
from __future__ import annotations

from typing import Any, Dict, List, Optional, Tuple

from .. import expr
from ..config.buffers import buffers_of, linker_region
from ..values import INT_TYPES, QUANTITY_TYPES
from .base import Generator, OutputDir


def instance_macros(block, comp: Dict[str, Any]) -> List[Tuple[str, int, str]]:
    """(NAME, value, comment) of one instance's SOC_<INST>_* macros."""
    inst = comp["name"].upper()
    macros: List[Tuple[str, int, str]] = []
    for region in comp["regions"]:
        stem = inst if region["base_key"] == "base" else f"{inst}_{region['name'].upper()}"
        macros.append((f"SOC_{stem}_BASE", region["base"], f"{region['name']} window"))
        macros.append((f"SOC_{stem}_SIZE", region["size"], "bytes"))
    irqs = [(n, p) for n, p in block.interrupts if comp.get(p) is not None]
    for name, param in irqs:
        suffix = "IRQ" if len(block.interrupts) == 1 else f"IRQ_{name.upper()}"
        macros.append((f"SOC_{inst}_{suffix}", comp[param], "GIC interrupt ID"))
    skip = {w.base_param for w in block.windows} | {p for _, p in block.interrupts}
    skip |= {w.size for w in block.windows if isinstance(w.size, str)}
    for pname, spec in block.params.items():
        if pname in skip or comp.get(pname) is None:
            continue
        if spec["type"] in INT_TYPES or spec["type"] in QUANTITY_TYPES:
            unit = {"frequency": "Hz", "time": "ps", "size": "bytes", "transfer_rate": "T/s"}.get(spec["type"], "")
            macros.append((f"SOC_{inst}_{pname.upper()}", comp[pname], unit))
        elif spec["type"] == "bool":
            macros.append((f"SOC_{inst}_{pname.upper()}", int(comp[pname]), "0 or 1"))
    for name, text, description in block.derived:
        macros.append((f"SOC_{inst}_{name}", int(expr.evaluate(text, comp)), description))
    return macros


class SocHeader(Generator):
    def generate(self, config: Optional[Dict[str, Any]], out: OutputDir) -> None:
        assert config is not None
        instances = []
        for comp in config["components"]:
            block = self.catalog.get(comp["type"])
            instances.append({"name": comp["name"], "type": comp["type"],
                              "macros": instance_macros(block, comp)})
        types = [(b, w) for b in self.catalog for w in b.register_windows()]
        top = next(c for c in config["components"] if c["name"] == config["cpu"]["stack_top"])
        out.write("include/soc.h", self.render("soc.h.j2", config=config, instances=instances,
                                               types=types, stack_top=linker_region(config, top)[1],
                                               buffers=buffers_of(config)))


class LinkerMemory(Generator):
    def generate(self, config: Optional[Dict[str, Any]], out: OutputDir) -> None:
        assert config is not None
        memories = []
        for c in config["components"]:
            if c["kind"] == "memory":
                start, end = linker_region(config, c)
                memories.append({"name": c["name"], "base": start, "size": end - start,
                                 "whole": (start, end - start) == (c["base"], c["size"])})
        out.write("include/soc_memory.ld", self.render("soc_memory.ld.j2", config=config,
                                                       memories=memories, buffers=buffers_of(config)))
