"""Model of the PL top: RTL block instances, their stream nets and FIFOs, clock
domains and one AXI4-Lite decoder per domain.

Every stream port of an RTL (kind hls) instance is wired either to another
RTL instance (an internal net) or to a top-level port.  Components without RTL
here (the AXI DMA is Xilinx IP) sit outside the top: a stream between such a
component and an RTL block becomes a top port named after the outside
endpoint, e.g. ``dma0_m_axis_mm2s_tdata``; a stream between two outside
components passes through the top.

A clock domain is the set of instances with one clock frequency (the hls
blocks and the outside stream endpoints, e.g. the DMA, whose `clock` says
which clock their stream ports run on); pl_top has one clock and one
synchronous active-low reset pin per domain, ``clk_100mhz`` / ``rst_100mhz_n``
(domain_name), and one AXI4-Lite slave ``s_axi_100mhz_*`` per domain with hls
blocks, decoded across that domain's register windows: each block's
s_axi_control runs on its own ap_clk (Vitis HLS convention), so the clock
crossing of the control path is the interconnect's (SmartConnect in
vivado/build_bd.tcl connects every block at its domain's clock).

A stream with a `depth` becomes a FIFO in pl_top: stereovp_axis_fifo within a
domain (depth 1 is raised to 2: full rate behind a registered tready needs
it), stereovp_axis_async_fifo between domains (depth rounded up to a power of
two, at least ASYNC_MIN_DEPTH, whatever the config's depth); `depth: 0` within
a domain is a wire.
"""
from __future__ import annotations

from decimal import Decimal
from typing import Any, Dict, List, Optional, Tuple

from .. import expr

AXIL_ADDR_BITS = 32
SYNC_MIN_DEPTH = 2
# Full rate through a Gray-pointer FIFO needs more words than the pointer round
# trip (write register, two m_clk synchroniser flops, read register, two s_clk
# flops: about six cycles at equal clocks); eight is the power of two above it.
ASYNC_MIN_DEPTH = 8


def domain_name(hz: int) -> str:
    """The name of a clock domain: its frequency in MHz, exactly ('100mhz', '73p3mhz')."""
    mhz = format((Decimal(hz) / Decimal(10 ** 6)).normalize(), "f")
    return mhz.replace(".", "p") + "mhz"


def domain_pins(hz: int) -> Dict[str, Any]:
    name = domain_name(hz)
    return {"hz": hz, "name": name, "clk": f"clk_{name}", "rst": f"rst_{name}_n",
            "mhz": f"{hz / 1e6:.6g}", "period": f"{1e9 / hz:.3f}"}


def _endpoint_clock(comps: Dict[str, Dict[str, Any]], stream: Dict[str, Any], end: str) -> Optional[int]:
    """The clock of one stream end; an end without one runs on the other end's."""
    other = "to" if end == "from" else "from"
    return comps[stream[f"{end}_instance"]].get("clock") or comps[stream[f"{other}_instance"]].get("clock")


def top_clocks(config: Dict[str, Any]) -> List[int]:
    """pl_top's clock frequencies, first use first: hls blocks and stream ends in config order."""
    ends = {s[f"{e}_instance"] for s in config.get("streams") or [] for e in ("from", "to")}
    freqs: List[int] = []
    for c in config["components"]:
        if (c["kind"] == "hls" or c["name"] in ends) and c.get("clock") and c["clock"] not in freqs:
            freqs.append(c["clock"])
    return freqs


def stream_fifo(depth: int, src_hz: int, dst_hz: int) -> Tuple[Optional[str], int, str]:
    """(module or None for a wire, its DEPTH, what the generated docs say about it)."""
    if src_hz != dst_hz:
        fifo = max(ASYNC_MIN_DEPTH, 1 << expr.clog2(max(depth, 1)))
        why = "" if fifo == depth else (
            f" (depth {depth} rounded up to a power of two)" if depth > ASYNC_MIN_DEPTH else
            f" (depth {depth} raised to the smallest asynchronous FIFO, {ASYNC_MIN_DEPTH})")
        return ("stereovp_axis_async_fifo", fifo,
                f"asynchronous FIFO clk_{domain_name(src_hz)} -> clk_{domain_name(dst_hz)}, {fifo} beats{why}")
    if depth == 0:
        return None, 0, "wire (depth 0)"
    fifo = max(SYNC_MIN_DEPTH, depth)
    why = "" if fifo == depth else f" (depth {depth} raised to {SYNC_MIN_DEPTH} for one beat per clock)"
    return "stereovp_axis_fifo", fifo, f"FIFO, {fifo} beats{why}"


def stream_plan(config: Dict[str, Any]) -> List[Dict[str, Any]]:
    """Per config stream: its ends' clocks and what pl_top puts between them."""
    comps = {c["name"]: c for c in config["components"]}
    plan = []
    for s in config.get("streams") or []:
        src_hz, dst_hz = _endpoint_clock(comps, s, "from"), _endpoint_clock(comps, s, "to")
        module, depth, text = stream_fifo(s.get("depth") or 0, src_hz, dst_hz)
        plan.append({"src_hz": src_hz, "dst_hz": dst_hz, "module": module, "depth": depth, "text": text})
    return plan


def _stream_nets(config: Dict[str, Any], rtl_names: set):
    net: Dict[Tuple[str, str], str] = {}          # (inst, port) of an RTL block -> signal prefix
    wires: List[Dict[str, Any]] = []
    ports: List[Dict[str, Any]] = []              # top-level stream ports
    passthrough: List[Dict[str, Any]] = []
    fifos: List[Dict[str, Any]] = []
    for i, (s, p) in enumerate(zip(config.get("streams") or [], stream_plan(config))):
        src = (s["from_instance"], s["from_port"])
        dst = (s["to_instance"], s["to_port"])
        src_rtl, dst_rtl = src[0] in rtl_names, dst[0] in rtl_names
        src_hz, dst_hz, module, depth, text = p["src_hz"], p["dst_hz"], p["module"], p["depth"], p["text"]
        w = s["width"]
        if not src_rtl:                            # outside -> top slave port
            ports.append({"name": f"{src[0]}_{src[1]}", "dir": "in", "width": w,
                          "comment": f"from {s['from']}, {domain_pins(src_hz)['clk']}"})
        if not dst_rtl:                            # top master port -> outside
            ports.append({"name": f"{dst[0]}_{dst[1]}", "dir": "out", "width": w,
                          "comment": f"to {s['to']}, {domain_pins(dst_hz)['clk']}"})
        if module:
            a = f"st{i}_s" if src_rtl else f"{src[0]}_{src[1]}"
            b = f"st{i}_m" if dst_rtl else f"{dst[0]}_{dst[1]}"
            for name, rtl in ((a, src_rtl), (b, dst_rtl)):
                if rtl:
                    wires.append({"name": name, "width": w, "comment": f"{s['from']} -> {s['to']}: {text}"})
            fifos.append({"name": f"u_fifo_st{i}", "module": module, "depth": depth, "width": w, "s": a, "m": b,
                          "s_dom": domain_pins(src_hz), "m_dom": domain_pins(dst_hz), "comment": text,
                          "from": s["from"], "to": s["to"]})
            a_net, b_net = a, b
        elif src_rtl and dst_rtl:
            wires.append({"name": f"st{i}", "width": w, "comment": f"{s['from']} -> {s['to']}: {text}"})
            a_net = b_net = f"st{i}"
        elif src_rtl or dst_rtl:
            a_net = b_net = f"{dst[0]}_{dst[1]}" if src_rtl else f"{src[0]}_{src[1]}"
        else:
            a_net, b_net = f"{src[0]}_{src[1]}", f"{dst[0]}_{dst[1]}"
            passthrough.append({"src": a_net, "dst": b_net})
        net[src], net[dst] = a_net, b_net
    return net, wires, ports, passthrough, fifos


def top_model(config: Dict[str, Any], catalog: Any) -> Dict[str, Any]:
    rtl = [c for c in config["components"] if c["kind"] == "hls"]
    net, wires, ports, passthrough, fifos = _stream_nets(config, {c["name"] for c in rtl})
    used = {c["clock"] for c in rtl} | {f[k]["hz"] for f in fifos for k in ("s_dom", "m_dom")}
    domains = [domain_pins(hz) for hz in top_clocks(config) if hz in used]
    by_hz = {d["hz"]: d for d in domains}
    axil: Dict[int, Dict[str, Any]] = {}
    instances = []
    for comp in rtl:
        block = catalog.get(comp["type"])
        window = block.register_windows()[0]
        dom = by_hz[comp["clock"]]
        params = [{"name": n, "value": v} for n, v in block.verilog_params(comp)]
        streams = []
        for sp in block.streams:
            key = (comp["name"], sp.name)
            if key not in net:                     # unconnected: expose on the top
                name = f"{comp['name']}_{sp.name}"
                width = int(expr.evaluate(sp.width, comp))
                ports.append({"name": name, "dir": sp.direction, "width": width,
                              "comment": f"not connected in the config, {dom['clk']}"})
                net[key] = name
            streams.append({"port": sp.name, "dir": sp.direction, "net": net[key]})
        bus = axil.setdefault(dom["hz"], {**dom, "p": f"axil_{dom['name']}_", "axi": f"s_axi_{dom['name']}",
                                          "instances": []})
        aw = expr.clog2(window.size)
        inst = {"name": comp["name"], "module": block.type, "params": params, "dom": dom, "bus": bus,
                "slot": len(bus["instances"]), "streams": streams, "base": comp["base"], "size": window.size,
                "aw": aw, "match": comp["base"] >> aw, "match_bits": AXIL_ADDR_BITS - aw}
        bus["instances"].append(inst)
        instances.append(inst)
    buses = [axil[d["hz"]] for d in domains if d["hz"] in axil]
    for bus in buses:
        bus["max_aw"] = max(i["aw"] for i in bus["instances"])
    return {"config": config, "instances": instances, "wires": wires, "ports": ports, "fifos": fifos,
            "passthrough": passthrough, "addr_bits": AXIL_ADDR_BITS, "domains": domains, "buses": buses}
