"""docs/memory_map.md, docs/resources.md and resources.json for a config."""
from __future__ import annotations

import json
from typing import Any, Dict, List, Optional

from .. import expr
from ..catalog import Register
from ..config.buffers import buffers_of
from ..resources import estimate
from ..units import format_quantity
from .base import Generator, OutputDir
from .pl_top import stream_plan, top_model


def bits_text(f) -> str:
    return str(f.lsb) if f.width == 1 else f"{f.msb}:{f.lsb}"


def access_text(reg: Register) -> str:
    modes = sorted({f.access for f in reg.fields})
    return "/".join(modes)


def resource_report(config: Dict[str, Any], catalog: Any) -> Dict[str, Any]:
    rows: List[Dict[str, Any]] = []
    total = {"bram18k": 0, "lut": 0, "ff": 0, "dsp": 0}
    calibrated = set()
    for comp in config["components"]:
        block = catalog.get(comp["type"])
        if not block.line_buffers and not block.formulas:
            continue
        est = estimate(block, comp)
        rows.append({"name": comp["name"], "type": comp["type"], **est})
        if block.rtl_datapath:
            calibrated.add(block.type)
        for key in total:
            total[key] += est.get(key, 0)
    notes = ("BRAM18K from line buffers (RAMB18 aspect ratios, RAMB36 = 2); LUT/FF/DSP from the "
             "catalog formulas: ")
    if calibrated:
        notes += (f"calibrated against Yosys synth_xilinx (xcup) for the blocks with an RTL datapath "
                  f"({', '.join(sorted(calibrated))}: LUT and FF within 20 %, DSP exact over "
                  f"bench/rtl_resources.py's grid), rough pre-synthesis figures for the others.")
    else:
        notes += "rough pre-synthesis figures."
    return {"platform": config["platform"]["name"], "instances": rows, "total": total, "notes": notes}


def param_rows(block, comp) -> List[Dict[str, str]]:
    rows = []
    for name, spec in block.params.items():
        value = comp.get(name)
        if value is None:
            continue
        shown = format_quantity(spec["type"], value) if spec["type"] in (
            "size", "frequency", "time", "transfer_rate") else (
            f"0x{value:X}" if spec["type"] == "address" else str(value))
        rows.append({"name": name, "value": shown, "description": spec.get("description", "")})
    for name, text, description in block.derived:
        value = int(expr.evaluate(text, comp))
        rows.append({"name": f"{name} = {text}", "value": f"0x{value:X}", "description": description})
    return rows


class Docs(Generator):
    def generate(self, config: Optional[Dict[str, Any]], out: OutputDir) -> None:
        assert config is not None
        report = resource_report(config, self.catalog)
        regions = []
        for comp in config["components"]:
            for r in comp["regions"]:
                regions.append({"comp": comp, "region": r})
        regions.sort(key=lambda x: x["region"]["base"])
        instances = []
        for comp in config["components"]:
            block = self.catalog.get(comp["type"])
            instances.append({"comp": comp, "block": block, "params": param_rows(block, comp),
                              "windows": block.register_windows()})
        ctx = dict(config=config, regions=regions, instances=instances, report=report,
                   streams_rtl=stream_plan(config), domains=top_model(config, self.catalog)["domains"],
                   buffers=buffers_of(config), bits_text=bits_text, access_text=access_text)
        out.write("docs/memory_map.md", self.render("memory_map.md.j2", **ctx))
        out.write("docs/resources.md", self.render("resources.md.j2", **ctx))
        out.write("resources.json", json.dumps(report, indent=2) + "\n")
