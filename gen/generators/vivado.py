"""Vivado hand-off: vivado/build_bd.tcl and constraints/clocks.xdc.

build_bd.tcl packages every hls block type as an IP (ipx::, from the generated
RTL, with the catalog's registers in its memory map) and builds a block design
of the config: the Zynq UltraScale+ PS (zynq_ultra_ps_e) with one PL clock and
one proc_sys_reset per clock domain, the AXI DMAs in direct register mode with
the config's widths, SmartConnects from the PS master ports to every register
window and from the DMAs to their HP ports, the accelerator chain with an
axis_data_fifo of the stream's depth on every stream that has one or whose
ends' clocks differ (clock converting there), the interrupts on pl_ps_irq0/1 at
the bit of their GIC ID, and the address map of the config.

A component that is neither an hls block nor a DMA but ends a stream (a
camera_input: the camera and its receiver are off chip) is outside the block
design, as it is outside pl_top: its stream becomes an external AXI4-Stream
interface port named as pl_top's (e.g. cam_left_m_axis) on an external clock
port at the component's clock (cam_left_clk, with its own proc_sys_reset), into
an independent-clock FIFO (the off-chip clock is unrelated to the PL clocks,
whatever its frequency); its register window becomes an external AXI4-Lite
master port (cam_left_s_axi, with the clock and reset it is driven on as output
ports) at the window's address, on the clock of the blocks its streams feed.

What a Zynq UltraScale+ cannot do is stated, not papered over: an interrupt ID
outside the PL-to-PS ranges (SPI 121-128, 136-143) stays unconnected with a
warning, and a register window outside the PS master ports' apertures or more
than four clock domains stop the script with an error.
"""
from __future__ import annotations

from typing import Any, Dict, List, Optional, Tuple

from .. import expr
from ..catalog import Block
from .base import Generator, OutputDir
from .fusesoc import PART, VERSION, hls_instances
from .ipxact import ACCESS
from .pl_top import domain_name, domain_pins, top_model
from .rtl import block_modules, verilog_params

# PS master ports and their apertures (UG1085 "PL AXI Interfaces"): name, PS8 CONFIG key, base, size.
PS_MASTERS = [("M_AXI_HPM0_FPD", "PSU__USE__M_AXI_GP0", "maxihpm0_fpd_aclk", 0xA0000000, 0x10000000),
              ("M_AXI_HPM1_FPD", "PSU__USE__M_AXI_GP1", "maxihpm1_fpd_aclk", 0xB0000000, 0x10000000),
              ("M_AXI_HPM0_LPD", "PSU__USE__M_AXI_GP2", "maxihpm0_lpd_aclk", 0x80000000, 0x20000000)]
# PL-to-PS interrupt groups: (PS pin, first GIC SPI ID); 8 lines each.
IRQ_GROUPS = [("pl_ps_irq0", 121), ("pl_ps_irq1", 136)]
MAX_PL_CLOCKS = 4
HP_DDR_LOW = 0x80000000      # the HP ports' DDR_LOW segment: 0 .. 2 GiB


def _mhz(hz: int) -> str:
    return f"{hz / 1e6:.6g}"


def clock_domains(config: Dict[str, Any]) -> List[int]:
    """Distinct clock frequencies of the PL (hls blocks, DMAs, their HP ports), first use first."""
    freqs: List[int] = []
    ports = config["interconnect"].get("ports", {})
    for comp in config["components"]:
        if comp["kind"] in ("hls", "dma"):
            wanted = [comp["clock"]]
            if comp["kind"] == "dma":
                wanted.append(ports[comp["port"]]["clock"])
            freqs += [f for f in wanted if f not in freqs]
    return freqs


def hp_port(name: str) -> Optional[Tuple[str, int, str]]:
    """(PS slave interface, PS8 GP index, clock pin) of an interconnect port named hpN or hpcN."""
    for prefix, first, iface, clk in (("hpc", 0, "S_AXI_HPC{}_FPD", "saxihpc{}_fpd_aclk"),
                                      ("hp", 2, "S_AXI_HP{}_FPD", "saxihp{}_fpd_aclk")):
        rest = name[len(prefix):]
        if name.startswith(prefix) and rest.isdigit() and int(rest) < (2 if prefix == "hpc" else 4):
            n = int(rest)
            return iface.format(n), first + n, clk.format(n)
    return None


def irq_pin(irq: int) -> Optional[Tuple[str, int]]:
    for pin, first in IRQ_GROUPS:
        if first <= irq < first + 8:
            return pin, irq - first
    return None


def _register_rows(block: Block) -> List[Dict[str, Any]]:
    rows = []
    for reg in block.register_windows()[0].registers:
        for i in range(reg.count):
            fields = []
            for f in reg.fields:
                access, modified, read_action = ACCESS[f.access]
                fields.append({"name": f.name, "lsb": f.lsb, "width": f.width, "access": access,
                               "modified": modified or "", "read_action": read_action or ""})
            rows.append({"name": reg.name if reg.count == 1 else f"{reg.name}_{i}",
                         "offset": reg.offset + i * reg.stride, "description": reg.description, "fields": fields})
    return rows


def _tcl_text(text: str) -> str:
    """A Tcl word in braces: braces and backslashes dropped (descriptions only)."""
    return "{" + text.replace("{", "(").replace("}", ")").replace("\\", "/") + "}"


def _interrupts(comps: List[Dict[str, Any]]) -> Tuple[List[Dict[str, Any]], List[Dict[str, Any]]]:
    """(connected, unconnectable) interrupt pins: on a pl_ps_irq line, or outside those IDs."""
    irqs, unmapped = [], []
    for c in comps:
        for line, irq in sorted((k, v) for k, v in c["irqs"].items() if not k.startswith("_")):
            pin = f"{c['name']}/interrupt" if c["kind"] == "hls" else f"{c['name']}/{line}_introut"
            where = irq_pin(irq)
            (irqs if where else unmapped).append({"pin": pin, "irq": irq, "group": where[0] if where else "",
                                                   "bit": where[1] if where else 0})
    return irqs, unmapped


def _in_design(comp: Dict[str, Any]) -> bool:
    """A cell of the block design (a packaged hls block, an AXI DMA); the rest is off chip."""
    return comp["kind"] in ("hls", "dma")


def _externals(config: Dict[str, Any], comps: Dict[str, Dict[str, Any]], dom: Dict[int, int],
               errors: List[str]) -> List[Dict[str, Any]]:
    """The stream endpoints outside the design: their stream ports, the clock port
    those run on, and the PL domain their register window is driven on (that of
    the first block their streams meet)."""
    ext: Dict[str, Dict[str, Any]] = {}
    for s in config.get("streams") or []:
        for inst, port, other, mode in ((s["from_instance"], s["from_port"], s["to_instance"], "Slave"),
                                        (s["to_instance"], s["to_port"], s["from_instance"], "Master")):
            comp = comps[inst]
            if _in_design(comp):
                continue
            if not _in_design(comps[other]):
                errors.append(f"stream {s['from']} -> {s['to']}: both ends are outside the block design")
                continue
            e = ext.setdefault(inst, {"name": inst, "clk": f"{inst}_clk", "hz": comp["clock"], "reset": f"rst_{inst}",
                                      "regs": f"{inst}_s_axi", "domain": dom[comps[other]["clock"]], "ports": []})
            e["ports"].append({"name": f"{inst}_{port}", "mode": mode, "bytes": (s["width"] + 7) // 8})
    return list(ext.values())


def _end(inst: str, port: str, comps: Dict[str, Dict[str, Any]], dom: Dict[int, int]) -> Dict[str, str]:
    """A stream end's interface, clock and reset as Tcl getters: a cell's pins (Xilinx
    IP names its streams in upper case) or the external ports of _externals."""
    comp = comps[inst]
    if not _in_design(comp):
        return {"intf": f"[get_bd_intf_ports {inst}_{port}]", "clk": f"[get_bd_ports {inst}_clk]",
                "rstn": f"[get_bd_pins rst_{inst}/peripheral_aresetn]"}
    d = dom[comp["clock"]]
    return {"intf": f"[get_bd_intf_pins {inst}/{port.upper() if comp['kind'] == 'dma' else port}]",
            "clk": f"[get_bd_pins ps/pl_clk{d}]", "rstn": f"[get_bd_pins rst_{domain_name(comp['clock'])}/peripheral_aresetn]"}


def _streams(config: Dict[str, Any], comps: Dict[str, Dict[str, Any]], dom: Dict[int, int]) -> List[Dict[str, Any]]:
    """Each config stream's two ends and its FIFO."""
    streams = []
    for i, s in enumerate(config.get("streams") or []):
        src, dst = (_end(s["from_instance"], s["from_port"], comps, dom), _end(s["to_instance"], s["to_port"], comps, dom))
        depth = s.get("depth") or 0
        crossing = src["clk"] != dst["clk"]
        fifo = None
        if depth or crossing:                      # a clock crossing needs one even at depth 0
            fifo = {"name": f"fifo_st{i}", "depth": max(16, 1 << expr.clog2(max(depth, 1))),
                    "bytes": (s["width"] + 7) // 8, "async": int(crossing)}
        streams.append({"from": s["from"], "to": s["to"], "src": src, "dst": dst, "fifo": fifo, "depth": depth})
    return streams


def bd_model(config: Dict[str, Any], catalog: Any) -> Dict[str, Any]:
    domains = clock_domains(config)
    dom = {f: i for i, f in enumerate(domains)}
    comps = {c["name"]: c for c in config["components"]}
    hls = hls_instances(config)
    dmas = [c for c in config["components"] if c["kind"] == "dma"]
    types = []
    for c in hls:
        if c["type"] not in [t["type"] for t in types]:
            block = catalog.get(c["type"])
            types.append({"type": c["type"], "files": [f"{m}.v" for m in block_modules(block)],
                          "streams": [s.name for s in block.streams], "registers": _register_rows(block),
                          "size": block.register_windows()[0].size})
    slaves, errors = [], []
    externals = _externals(config, comps, dom, errors)
    windows = [(c, f"{c['name']}/s_axi_control" if c["kind"] == "hls" else f"{c['name']}/S_AXI_LITE", "pins",
                dom[c["clock"]]) for c in hls + dmas]
    windows += [(comps[e["name"]], e["regs"], "ports", e["domain"]) for e in externals if comps[e["name"]]["regions"]]
    for c, pin, getter, domain in windows:
        seg = f"{pin}/Reg"
        region = c["regions"][0]
        master = next((m for m in PS_MASTERS if m[3] <= region["base"] and
                       region["base"] + region["size"] <= m[3] + m[4]), None)
        if master is None:
            errors.append(f"{c['name']}: window 0x{region['base']:X} is in no PS master aperture "
                          f"(M_AXI_HPM0_FPD 0xA0000000, M_AXI_HPM1_FPD 0xB0000000, M_AXI_HPM0_LPD 0x80000000)")
            continue
        slaves.append({"name": c["name"], "intf": f"[get_bd_intf_{getter} {pin}]", "seg": seg, "base": region["base"],
                       "size": region["size"], "master": master[0], "domain": domain})
    masters = []
    for m in PS_MASTERS:
        mine = [s for s in slaves if s["master"] == m[0]]
        if mine:
            clocks = sorted({s["domain"] for s in mine})
            masters.append({"iface": m[0], "use": m[1], "aclk": m[2], "slaves": mine, "clocks": clocks,
                            "domain": clocks[0], "smc": f"smc_{m[0].lower()}"})
    hps = []
    ports = config["interconnect"].get("ports", {})
    for pname in ports:
        if pname.startswith("_"):
            continue
        users = [d for d in dmas if d["port"] == pname]
        if not users:
            continue
        hp = hp_port(pname)
        if hp is None:
            errors.append(f"interconnect port {pname}: not an HP port name (hp0..hp3, hpc0, hpc1)")
            continue
        pdom = dom[ports[pname]["clock"]]
        clocks = [pdom] + sorted({dom[d["clock"]] for d in users} - {pdom})
        hps.append({"name": pname, "iface": hp[0], "gp": hp[1], "aclk": hp[2], "width": ports[pname]["data_width"],
                    "domain": pdom, "clocks": clocks, "dmas": users, "smc": f"smc_{pname}",
                    "ddr_seg": f"ps/SAXIGP{hp[1]}/{hp[0].split('_')[2]}_DDR_LOW"})
    ddr = [c for c in config["components"] if c["type"] == "ddr4"]
    irqs, unmapped = _interrupts(hls + dmas)
    streams = _streams(config, comps, dom)
    if len(domains) > MAX_PL_CLOCKS:
        errors.append(f"{len(domains)} clock domains; the PS has {MAX_PL_CLOCKS} PL clocks (pl_clk0..3)")
    domains_names = [domain_name(f) for f in domains]
    return {"config": config, "platform": config["platform"]["name"], "part": PART, "version": VERSION,
            "domains": [{"index": i, "hz": f, "mhz": _mhz(f), "name": domain_name(f)} for i, f in enumerate(domains)],
            "types": types, "hls": [{"name": c["name"], "type": c["type"], "domain": dom[c["clock"]],
                              "params": [{"name": p["name"], "value": c[p["param"]]}
                                         for p in verilog_params(catalog.get(c["type"]))]} for c in hls],
            "dmas": [{"c": d, "domain": dom[d["clock"]]} for d in dmas], "masters": masters, "hps": hps,
            "ddr": [{"name": d["name"], "base": d["base"], "range": min(d["size"], HP_DDR_LOW - d["base"])}
                    for d in ddr if d["base"] < HP_DDR_LOW],
            "irqs": irqs, "unmapped_irqs": unmapped, "streams": streams, "errors": errors,
            "externals": [{**e, "mhz": _mhz(e["hz"]), "domain_name": domains_names[e["domain"]]} for e in externals],
            "irq_groups": sorted({i["group"] for i in irqs}), "tcl_text": _tcl_text}


def xdc_model(config: Dict[str, Any], catalog: Any) -> Dict[str, Any]:
    """pl_top's clock pins, one per domain, and the Gray-pointer crossings of its
    asynchronous FIFOs (write pointer into m_clk, read pointer into s_clk)."""
    top = top_model(config, catalog)
    crossings = []
    for f in top["fifos"]:
        if f["module"] == "stereovp_axis_async_fifo":
            crossings += [{"name": f["name"], "src": "wgray", "dst": "wgray_m1", "period": f["m_dom"]["period"]},
                          {"name": f["name"], "src": "rgray", "dst": "rgray_s1", "period": f["s_dom"]["period"]}]
    domains = clock_domains(config)
    comps = {c["name"]: c for c in config["components"]}
    externals = _externals(config, comps, {f: i for i, f in enumerate(domains)}, [])
    return {"platform": config["platform"]["name"], "domains": top["domains"], "crossings": crossings,
            "bd_domains": [{**domain_pins(f), "index": i} for i, f in enumerate(domains)],
            "bd_externals": [{**domain_pins(e["hz"]), "port": e["clk"]} for e in externals]}


class Vivado(Generator):
    def generate(self, config: Optional[Dict[str, Any]], out: OutputDir) -> None:
        assert config is not None
        if hls_instances(config):
            out.write("vivado/build_bd.tcl", self.render("vivado_build_bd.tcl.j2", **bd_model(config, self.catalog)))
        out.write("constraints/clocks.xdc", self.render("clocks.xdc.j2", **xdc_model(config, self.catalog)))
