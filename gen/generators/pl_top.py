"""Model of the PL top: RTL block instances, their stream nets and the AXI4-Lite decoder.

Every stream port of an RTL (kind hls) instance is wired either to another
RTL instance (an internal net) or to a top-level port.  Components without RTL
here (the AXI DMA is Xilinx IP) sit outside the top: a stream between such a
component and an RTL block becomes a top port named after the outside
endpoint, e.g. ``dma0_m_axis_mm2s_tdata``; a stream between two outside
components passes straight through the top.
"""
from __future__ import annotations

from typing import Any, Dict, List, Tuple

from .. import expr

AXIL_ADDR_BITS = 32


def _stream_nets(config: Dict[str, Any], rtl_names: set):
    net: Dict[Tuple[str, str], str] = {}          # (inst, port) of an RTL block -> signal prefix
    wires: List[Dict[str, Any]] = []
    ports: List[Dict[str, Any]] = []              # top-level stream ports
    passthrough: List[Dict[str, Any]] = []
    for i, s in enumerate(config.get("streams") or []):
        src = (s["from_instance"], s["from_port"])
        dst = (s["to_instance"], s["to_port"])
        src_rtl, dst_rtl = src[0] in rtl_names, dst[0] in rtl_names
        if src_rtl and dst_rtl:
            name = f"st{i}"
            wires.append({"name": name, "width": s["width"], "from": s["from"], "to": s["to"]})
            net[src] = net[dst] = name
        elif src_rtl:                              # RTL -> outside: top master port
            name = f"{dst[0]}_{dst[1]}"
            ports.append({"name": name, "dir": "out", "width": s["width"], "comment": f"to {s['to']}"})
            net[src] = name
        elif dst_rtl:                              # outside -> RTL: top slave port
            name = f"{src[0]}_{src[1]}"
            ports.append({"name": name, "dir": "in", "width": s["width"], "comment": f"from {s['from']}"})
            net[dst] = name
        else:
            a, b = f"{src[0]}_{src[1]}", f"{dst[0]}_{dst[1]}"
            ports.append({"name": a, "dir": "in", "width": s["width"], "comment": f"from {s['from']}"})
            ports.append({"name": b, "dir": "out", "width": s["width"], "comment": f"to {s['to']}"})
            passthrough.append({"src": a, "dst": b})
    return net, wires, ports, passthrough


def top_model(config: Dict[str, Any], catalog: Any) -> Dict[str, Any]:
    rtl = [c for c in config["components"] if c["kind"] == "hls"]
    net, wires, ports, passthrough = _stream_nets(config, {c["name"] for c in rtl})
    instances = []
    for comp in rtl:
        block = catalog.get(comp["type"])
        window = block.register_windows()[0]
        params = [{"name": n.upper(), "value": comp[n]} for n, spec in block.params.items()
                  if spec["type"] == "int" and n not in ("base", "irq")]
        streams = []
        for sp in block.streams:
            key = (comp["name"], sp.name)
            if key not in net:                     # unconnected: expose on the top
                name = f"{comp['name']}_{sp.name}"
                width = int(expr.evaluate(sp.width, comp))
                ports.append({"name": name, "dir": sp.direction, "width": width,
                              "comment": "not connected in the config"})
                net[key] = name
            streams.append({"port": sp.name, "dir": sp.direction, "net": net[key]})
        aw = expr.clog2(window.size)
        instances.append({"name": comp["name"], "module": block.type, "params": params,
                          "streams": streams, "base": comp["base"], "size": window.size, "aw": aw,
                          "match": comp["base"] >> aw, "match_bits": AXIL_ADDR_BITS - aw})
    return {"config": config, "instances": instances, "wires": wires, "ports": ports,
            "passthrough": passthrough, "addr_bits": AXIL_ADDR_BITS,
            "max_aw": max([i["aw"] for i in instances] or [1])}
