"""Verilog-2005 outputs: register files, block skeletons, shared RTL, the PL top.

Register files exist for every register window of the types in the config;
block skeletons for the `kind: hls` types (the PL accelerators).  Other PL
components (the AXI DMA is Xilinx IP) appear on the PL top's boundary.
"""
from __future__ import annotations

from typing import Any, Dict, List, Optional

from .. import expr
from ..catalog import Block, Register, Window
from .base import Generator, OutputDir

SKIP_PARAMS = ("base", "irq", "clock")


def element_model(reg: Register, index: int) -> Dict[str, Any]:
    m = reg.spec_masks()
    owned = 0
    for f in reg.fields:
        owned |= f.mask
    ident = reg.name if reg.count == 1 else f"{reg.name}_{index}"
    store = m["rw"] | m["wo"]
    offset = reg.offset + index * reg.stride
    return {"id": f"r_{ident}", "reg": reg.name, "index": index, "offset": offset,
            "word": offset // 4, "label": ident, "reset": reg.reset, "reset_param": reg.reset_param, "store": store,
            "w1c": m["w1c"], "w1s": m["w1s"], "tow": m["tow"], "wo": m["wo"], "rc": m["rc"],
            "hw_first": m["hw_first"] & owned,
            "owned": owned, "writable": bool(store | m["w1c"] | m["w1s"] | m["tow"])}


def regs_model(block: Block, window: Window) -> Dict[str, Any]:
    elements, registers = [], []
    for reg in window.registers:
        ids = []
        for i in range(reg.count):
            e = element_model(reg, i)
            elements.append(e)
            ids.append(e["id"])
        registers.append({"name": reg.name, "count": reg.count, "ids": ids, "reg": reg})
    return {"module": f"{block.namespace(window)}_regs", "aw": expr.clog2(window.size),
            "elements": elements, "registers": registers, "block": block, "window": window}


def verilog_params(block: Block) -> List[Dict[str, str]]:
    """Module parameters: the block's integer parameters with their catalog defaults."""
    result = []
    for name, spec in block.params.items():
        if name in SKIP_PARAMS or spec["type"] not in ("int",):
            continue
        if "default_expr" in spec:
            default = expr.to_verilog(spec["default_expr"])
        else:
            default = str(spec.get("default", spec.get("min", 0)))
        result.append({"name": name.upper(), "default": default, "param": name,
                       "description": spec.get("description", "")})
    return result


def skeleton_model(block: Block) -> Dict[str, Any]:
    window = block.register_windows()[0]
    ins = [{"name": s.name, "width": expr.to_verilog(s.width)} for s in block.streams if s.direction == "in"]
    outs = [{"name": s.name, "width": expr.to_verilog(s.width)} for s in block.streams if s.direction == "out"]
    for i, o in enumerate(outs):   # {out0, out1, ...}: the last output sits at bit 0
        later = [f"({x['width']})" for x in outs[i + 1:]]
        o["offset"] = " + ".join(later) if later else "0"
    extra = [r.name for r in window.registers if r.name not in ("CTRL", "GIE", "IER", "ISR", "WIDTH", "HEIGHT")]
    wg = block.window_generator
    lb = block.line_buffers[0] if block.line_buffers and wg else None
    # Line buffers beyond the window generator's are datapath memories: the
    # placeholder writes and reads them so that synthesis keeps their BRAM.
    # A memory placed by a non-integer parameter (spiking_stereo's neuron state,
    # BRAM or DDR by state_memory) has no Verilog count: the placeholder names it
    # in a comment instead of holding it.
    memories, unplaced = [], []
    for m in block.line_buffers[1 if lb else 0:]:
        try:
            memories.append({"name": m.name, "count": expr.to_verilog(m.count), "depth": expr.to_verilog(m.depth),
                             "width": f"({expr.to_verilog(m.rows)}) * ({expr.to_verilog(m.bits)})"})
        except expr.ExprError:
            unplaced.append(m.name)
    return {"module": block.type, "regs_module": f"{block.namespace(window)}_regs",
            "aw": expr.clog2(window.size), "params": verilog_params(block), "ins": ins, "outs": outs,
            "registers": window.registers, "extra_regs": extra,
            "latency": expr.to_verilog(block.latency or 1),
            "window": None if wg is None else {"size": expr.to_verilog(wg["size"]), "bits": expr.to_verilog(wg["bits"])},
            "line_buffer": None if lb is None else {"rows": expr.to_verilog(lb.rows),
                                                    "depth": expr.to_verilog(lb.depth),
                                                    "bits": expr.to_verilog(lb.bits)},
            "memories": memories, "unplaced_memories": unplaced, "block": block, "datapath": block.rtl_datapath}


def shared_modules(blocks: List[Block]) -> List[str]:
    """The shared RTL modules (stereovp_*.v) the hls blocks among `blocks` instantiate."""
    hls = [b for b in blocks if b.kind == "hls"]
    shared = ["stereovp_fold"] if hls else []
    if any(b.window_generator or b.line_buffers for b in hls):
        shared.append("stereovp_line_buffer")
    if any(b.window_generator for b in hls):
        shared += ["stereovp_window", "stereovp_window_clamp"]
    return shared


def block_modules(block: Block) -> List[str]:
    """Every module of one hls block's RTL, leaves first (its files.f order)."""
    regs = [f"{block.namespace(w)}_regs" for w in block.register_windows()]
    return shared_modules([block]) + regs + [block.type]


class Rtl(Generator):
    def generate(self, config: Optional[Dict[str, Any]], out: OutputDir) -> None:
        assert config is not None
        files: List[str] = []
        types = []
        for comp in config["components"]:
            if comp["type"] not in types:
                types.append(comp["type"])
        blocks = [self.catalog.get(t) for t in types]
        for name in shared_modules(blocks):
            out.write(f"rtl/{name}.v", self.render(f"{name}.v.j2"))
            files.append(f"{name}.v")
        for block in blocks:
            for window in block.register_windows():
                model = regs_model(block, window)
                out.write(f"rtl/{model['module']}.v", self.render(
                    "axil_regs.v.j2", source=_rel(block.file), **model))
                files.append(f"{model['module']}.v")
            if block.kind == "hls":
                out.write(f"rtl/{block.type}.v", self.render(
                    "block.v.j2", source=_rel(block.file), **skeleton_model(block)))
                files.append(f"{block.type}.v")
        top = self.top_model(config)
        for name in dict.fromkeys(f["module"] for f in top["fifos"]):
            out.write(f"rtl/{name}.v", self.render(f"{name}.v.j2"))
            files.append(f"{name}.v")
        out.write("rtl/pl_top.v", self.render("pl_top.v.j2", **top))
        files.append("pl_top.v")
        for inst in top["instances"]:
            # Verilator/simulator arguments of one instance: its module and parameters.
            out.write(f"rtl/params/{inst['name']}.vc", f"--top-module {inst['module']}\n" +
                      "".join(f"-G{p['name']}={p['value']}\n" for p in inst["params"]))
        out.write("rtl/files.f", "".join(f"{f}\n" for f in files))

    def top_model(self, config: Dict[str, Any]) -> Dict[str, Any]:
        from .pl_top import top_model
        return top_model(config, self.catalog)


def _rel(path: str) -> str:
    import os
    return os.path.relpath(path)
