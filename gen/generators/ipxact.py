"""IP-XACT (IEEE 1685-2014) component.xml of every hls block type of a config.

ipxact/<type>/component.xml: the AXI4-Lite control slave (AMBA4 AXI4-Lite), one
AXI4-Stream interface per stream port (AMBA4 AXI4Stream), clock, reset and
interrupt; the memory map with every register and field of the catalog (offset,
width, access, side effects, reset, description); the Verilog module with the
block's integer parameters (catalog defaults, `resolve="user"`) whose IDs the
port widths use; and the RTL file set. Validated against the 1685-2014 schema
(third_party/ipxact-1685-2014) in tests/gen/test_handoff.py.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
from typing import Any, Dict, List, Optional, Tuple

from .. import expr
from ..catalog import Block, Field, Register
from .base import Generator, OutputDir
from .rtl import block_modules, verilog_params
from .fusesoc import VERSION

NS = "http://www.accellera.org/XMLSchema/IPXACT/1685-2014"
XSI = "http://www.w3.org/2001/XMLSchema-instance"
VENDOR, LIBRARY = "stereovp", "hls"

# (access, modifiedWriteValue, readAction) of each catalog access mode.
ACCESS = {"rw": ("read-write", None, None), "ro": ("read-only", None, None), "wo": ("write-only", None, None),
          "w1c": ("read-write", "oneToClear", None), "w1s": ("read-write", "oneToSet", None),
          "tow": ("read-write", "oneToToggle", None), "rc": ("read-only", None, "clear")}
AXIL = [("AWADDR", "awaddr", "in", "aw"), ("AWVALID", "awvalid", "in", 1), ("AWREADY", "awready", "out", 1),
        ("WDATA", "wdata", "in", 32), ("WSTRB", "wstrb", "in", 4), ("WVALID", "wvalid", "in", 1),
        ("WREADY", "wready", "out", 1), ("BRESP", "bresp", "out", 2), ("BVALID", "bvalid", "out", 1),
        ("BREADY", "bready", "in", 1), ("ARADDR", "araddr", "in", "aw"), ("ARVALID", "arvalid", "in", 1),
        ("ARREADY", "arready", "out", 1), ("RDATA", "rdata", "out", 32), ("RRESP", "rresp", "out", 2),
        ("RVALID", "rvalid", "out", 1), ("RREADY", "rready", "in", 1)]
STREAM = [("TDATA", "tdata"), ("TVALID", "tvalid"), ("TREADY", "tready"), ("TLAST", "tlast"), ("TUSER", "tuser")]


def _q(tag: str) -> str:
    return f"{{{NS}}}{tag}"


def _sub(parent: ET.Element, tag: str, text: Any = None, **attrib: str) -> ET.Element:
    el = ET.SubElement(parent, _q(tag), {k: str(v) for k, v in attrib.items()})
    if text is not None:
        el.text = str(text)
    return el


def _named(parent: ET.Element, tag: str, name: str, description: str = "") -> ET.Element:
    el = _sub(parent, tag)
    _sub(el, "name", name)
    if description:
        _sub(el, "description", description)
    return el


def block_ports(block: Block, aw: int) -> List[Tuple[str, str, Any]]:
    """(name, direction, width) of the block module's ports; width an int or a
    Verilog expression over the module parameters."""
    ports: List[Tuple[str, str, Any]] = [("ap_clk", "in", 1), ("ap_rst_n", "in", 1)]
    ports += [(f"s_axi_control_{p}", d, aw if w == "aw" else w) for _, p, d, w in AXIL]
    ports.append(("interrupt", "out", 1))
    for s in block.streams:
        back = "out" if s.direction == "in" else "in"
        ports += [(f"{s.name}_tdata", s.direction, expr.to_verilog(s.width)), (f"{s.name}_tvalid", s.direction, 1),
                  (f"{s.name}_tready", back, 1), (f"{s.name}_tlast", s.direction, 1),
                  (f"{s.name}_tuser", s.direction, 1)]
    return ports


def _bus_interface(parent: ET.Element, name: str, bus: Tuple[str, str, str, str],
                   pairs: List[Tuple[str, str]], mode: str, memory_map: str = "") -> None:
    bi = _named(parent, "busInterface", name)
    vendor, library, bus_name, version = bus
    _sub(bi, "busType", vendor=vendor, library=library, name=bus_name, version=version)
    at = _sub(_sub(bi, "abstractionTypes"), "abstractionType")
    _sub(at, "abstractionRef", vendor=vendor, library=library, name=f"{bus_name}_rtl", version=version)
    maps = _sub(at, "portMaps")
    for logical, physical in pairs:
        pm = _sub(maps, "portMap")
        _sub(_sub(pm, "logicalPort"), "name", logical)
        _sub(_sub(pm, "physicalPort"), "name", physical)
    role = _sub(bi, mode)
    if memory_map:
        _sub(role, "memoryMapRef", memoryMapRef=memory_map)


def _field(reg_el: ET.Element, reg: Register, f: Field) -> None:
    el = _named(reg_el, "field", f.name, f.description or ("" if reg.implicit else reg.description))
    _sub(el, "bitOffset", f.lsb)
    reset = (reg.reset & f.mask) >> f.lsb
    _sub(_sub(_sub(el, "resets"), "reset"), "value", f"'h{reset:X}")
    _sub(el, "bitWidth", f.width)
    access, modified, read_action = ACCESS[f.access]
    # Hardware changes every field but plain rw/wo storage, and ap_ctrl_hs's
    # AP_START, which clears itself at ap_ready (gen/schema/hls.yaml).
    self_clearing = (reg.name, f.name) == ("CTRL", "AP_START")
    _sub(el, "volatile", "true" if f.access not in ("rw", "wo") or self_clearing else "false")
    _sub(el, "access", access)
    if modified:
        _sub(el, "modifiedWriteValue", modified)
    if read_action:
        _sub(el, "readAction", read_action)


def _registers(block_el: ET.Element, registers) -> None:
    for reg in registers:
        for i in range(reg.count):
            name = reg.name if reg.count == 1 else f"{reg.name}_{i}"
            description = reg.description
            if reg.reset_param:
                description = (description + " " if description else "") + \
                    f"Resets to the instance's {reg.reset_param} (catalog default shown)."
            el = _named(block_el, "register", name, description)
            _sub(el, "addressOffset", f"'h{reg.offset + i * reg.stride:X}")
            _sub(el, "size", 32)
            for f in reg.fields:
                _field(el, reg, f)


def component_xml(block: Block) -> str:
    window = block.register_windows()[0]
    aw = expr.clog2(window.size)
    root = ET.Element(_q("component"), {f"{{{XSI}}}schemaLocation": f"{NS} {NS}/index.xsd"})
    for tag, text in (("vendor", VENDOR), ("library", LIBRARY), ("name", block.type), ("version", VERSION)):
        _sub(root, tag, text)
    bis = _sub(root, "busInterfaces")
    _bus_interface(bis, "s_axi_control", ("amba.com", "AMBA4", "AXI4-Lite", "r0p0_0"),
                   [(lg, f"s_axi_control_{p}") for lg, p, _, _ in AXIL], "slave", "s_axi_control")
    for s in block.streams:
        _bus_interface(bis, s.name, ("amba.com", "AMBA4", "AXI4Stream", "r0p0_1"),
                       [(lg, f"{s.name}_{p}") for lg, p in STREAM], "slave" if s.direction == "in" else "master")
    for name, bus, logical in (("ap_clk", "clock", "CLK"), ("ap_rst_n", "reset", "RST"),
                               ("interrupt", "interrupt", "INTERRUPT")):
        _bus_interface(bis, name, ("xilinx.com", "signal", bus, "1.0"), [(logical, name)],
                       "master" if bus == "interrupt" else "slave")
    mm = _named(_sub(root, "memoryMaps"), "memoryMap", "s_axi_control")
    ab = _named(mm, "addressBlock", "Reg", f"{block.type} control and parameter registers")
    _sub(ab, "baseAddress", "'h0")
    _sub(ab, "range", f"'h{window.size:X}")
    _sub(ab, "width", 32)
    _sub(ab, "usage", "register")
    _registers(ab, window.registers)
    _model(root, block, aw)
    fs = _named(_sub(root, "fileSets"), "fileSet", "rtl")
    for module in block_modules(block):
        f = _sub(fs, "file")
        _sub(f, "name", f"../../rtl/{module}.v")
        _sub(f, "fileType", "verilogSource")
    _parameters(_sub(root, "parameters"), block, "parameter")
    ET.register_namespace("ipxact", NS)
    ET.register_namespace("xsi", XSI)
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def _parameters(parent: ET.Element, block: Block, tag: str) -> None:
    """Component parameters (ID = the Verilog name, value = the catalog default), or
    the module parameters, whose values are those IDs: port widths and the
    instantiation follow what the user sets."""
    for p in verilog_params(block):
        if tag == "parameter":
            el = _sub(parent, tag, parameterId=p["name"], resolve="user", type="int")
        else:
            el = _sub(parent, tag, usageType="nontyped")
        _sub(el, "name", p["name"])
        if p["description"]:
            _sub(el, "description", p["description"])
        _sub(el, "value", p["default"] if tag == "parameter" else p["name"])


def _model(root: ET.Element, block: Block, aw: int) -> None:
    model = _sub(root, "model")
    view = _named(_sub(model, "views"), "view", "rtl")
    _sub(view, "componentInstantiationRef", "verilog_rtl")
    inst = _named(_sub(model, "instantiations"), "componentInstantiation", "verilog_rtl")
    _sub(inst, "language", "Verilog")
    _sub(inst, "moduleName", block.type)
    _parameters(_sub(inst, "moduleParameters"), block, "moduleParameter")
    _sub(_sub(inst, "fileSetRef"), "localName", "rtl")
    ports = _sub(model, "ports")
    for name, direction, width in block_ports(block, aw):
        wire = _sub(_named(ports, "port", name), "wire")
        _sub(wire, "direction", direction)
        if width != 1:
            vec = _sub(_sub(wire, "vectors"), "vector")
            _sub(vec, "left", f"{width} - 1" if isinstance(width, int) else f"({width}) - 1")
            _sub(vec, "right", 0)


class IpXact(Generator):
    def generate(self, config: Optional[Dict[str, Any]], out: OutputDir) -> None:
        assert config is not None
        types: List[str] = []
        for comp in config["components"]:
            if comp["kind"] == "hls" and comp["type"] not in types:
                types.append(comp["type"])
        for t in types:
            out.write(f"ipxact/{t}/component.xml", component_xml(self.catalog.get(t)))
