"""The block catalog: gen/blocks/<type>.yaml, loaded and checked.

The catalog is the single definition of every register map; the C++ models,
soc.h and the RTL are generated from the objects built here.  A malformed entry
(overlapping registers, field bits out of place, a reset value with bits no
field owns, ...) is a catalog error reported with file:line:col like config
errors.
"""
from __future__ import annotations

import os
import re
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Tuple

from . import expr
from .errors import Errors, GenError, Loc, did_you_mean
from .values import SCALAR_TYPES, check_value, convert
from .yamlnode import Node, load_file

GEN_DIR = os.path.dirname(os.path.abspath(__file__))
BLOCKS_DIR = os.path.join(GEN_DIR, "blocks")
HLS_FILE = os.path.join(GEN_DIR, "schema", "hls.yaml")

ACCESS_MODES = ("rw", "ro", "wo", "w1c", "w1s", "tow", "rc")
RESERVED_MODES = ("error", "raz_wi")
# Which side wins when hardware and a bus access change a field in the same
# cycle (PeakRDL's `precedence`). Fields software can only clear, toggle or not
# write at all hold hardware events (done, ready, interrupt status): hardware
# first, so that no event is lost to a same-cycle read or write. Stored fields:
# software first, so that a command written in the cycle hardware clears it stays.
PRECEDENCES = ("hw", "sw")
HW_FIRST_ACCESS = ("ro", "rc", "w1c", "tow")
KINDS = ("memory", "peripheral", "dma", "hls")
C_NAME = re.compile(r"^[A-Z][A-Z0-9_]*$")
TYPE_NAME = re.compile(r"^[a-z][a-z0-9_]*$")
PARAM_SPEC_KEYS = {"type", "default", "required", "min", "max", "min_exclusive", "values",
                   "odd", "pow2", "multiple_of", "description"}
BLOCK_KEYS = {"type", "kind", "description", "params", "windows", "streams", "interrupts",
              "checks", "resources", "latency", "window_generator", "constants", "c_prefix",
              "registers", "derived", "rtl_datapath"}
# Datapath cores of the RTL block template: gen/templates/datapath/<name>.v.j2.
DATAPATH_DIR = os.path.join(GEN_DIR, "templates", "datapath")


@dataclass(frozen=True)
class Field:
    name: str
    lsb: int
    msb: int
    access: str
    description: str = ""
    precedence: str = ""   # "hw" or "sw"; "" = the default of the access mode

    @property
    def hw_first(self) -> bool:
        return (self.precedence or ("hw" if self.access in HW_FIRST_ACCESS else "sw")) == "hw"

    @property
    def width(self) -> int:
        return self.msb - self.lsb + 1

    @property
    def mask(self) -> int:
        return ((1 << self.width) - 1) << self.lsb


@dataclass(frozen=True)
class Register:
    name: str
    offset: int
    reset: int
    fields: Tuple[Field, ...]
    count: int = 1
    stride: int = 4
    description: str = ""
    reset_param: str = ""   # the reset is this instance parameter's value; `reset` holds its default

    @property
    def implicit(self) -> bool:
        """True when the register has no declared fields (one 32-bit field named like it)."""
        return len(self.fields) == 1 and self.fields[0].name == self.name and self.fields[0].width == 32

    @property
    def end(self) -> int:
        return self.offset + (self.count - 1) * self.stride + 4

    def mask(self, access: str) -> int:
        """Bits of this register with the given access mode."""
        result = 0
        for f in self.fields:
            if f.access == access:
                result |= f.mask
        return result

    def spec_masks(self) -> Dict[str, int]:
        """The RegisterSpec masks (models/common/register_spec.h)."""
        masks = {m: self.mask(m) for m in ("rw", "w1c", "w1s", "tow", "wo", "rc")}
        masks["hw_first"] = sum(f.mask for f in self.fields if f.hw_first)
        return masks


@dataclass(frozen=True)
class Window:
    name: str
    base_param: str
    size: Any            # int bytes, or the name of the parameter holding it (memories)
    c_prefix: str
    registers: Tuple[Register, ...]
    memory: str = ""     # linker MEMORY region name for memories
    constants: Tuple[Tuple[str, int], ...] = ()
    reserved: str = "error"  # offsets without a register: "error" (DECERR/SLVERR) or "raz_wi"


@dataclass(frozen=True)
class StreamPort:
    name: str
    direction: str       # "in" or "out"
    width: Any           # int or expression over params
    # What the data means, as expressions over params (e.g. max_disparity):
    # the two ends of a stream must agree on every key both declare.
    carries: Tuple[Tuple[str, Any], ...] = ()
    max_value: Any = None   # largest value a beat carries; must fit `width` bits


@dataclass(frozen=True)
class LineBuffer:
    name: str
    rows: Any
    depth: Any
    bits: Any
    count: Any = 1       # identical memories (an HLS array partitioned into one per row, image, ...)


@dataclass
class Block:
    type: str
    kind: str
    description: str
    file: str
    params: Dict[str, Dict[str, Any]]
    param_locs: Dict[str, Loc]
    windows: List[Window]
    streams: List[StreamPort]
    interrupts: List[Tuple[str, str]]            # (name, param)
    checks: List[Dict[str, str]]
    line_buffers: List[LineBuffer] = field(default_factory=list)
    formulas: Dict[str, str] = field(default_factory=dict)   # lut/ff/dsp
    latency: Any = 0
    window_generator: Optional[Dict[str, Any]] = None
    derived: List[Tuple[str, str, str]] = field(default_factory=list)  # (NAME, expr, description)
    rtl_datapath: str = ""   # datapath template of the RTL block; "" = the placeholder core

    def stream(self, name: str) -> Optional[StreamPort]:
        return next((s for s in self.streams if s.name == name), None)

    def default_order(self) -> List[str]:
        """The parameters, each expression default after every parameter it reads:
        the order a config resolves them in (C++ member initialisers need it too)."""
        ordered: List[str] = []

        def visit(name: str) -> None:
            if name not in ordered:
                for dep in default_reads(self.params, name):
                    visit(dep)
                ordered.append(name)

        for name in self.params:
            visit(name)
        return ordered

    def register_windows(self) -> List[Window]:
        return [w for w in self.windows if w.registers]

    def verilog_params(self, values: Dict[str, Any]) -> List[Tuple[str, Any]]:
        """The Verilog parameters of an instance with these resolved values: its
        integer parameters but the bus ones (pl_top, rtl/params/*.vc, and the VP's
        choice of a Verilated model all use this list)."""
        return [(n.upper(), values[n]) for n, spec in self.params.items()
                if spec["type"] == "int" and n not in ("base", "irq")]

    def namespace(self, window: Window) -> str:
        """C++ namespace suffix: the type, plus the window name if there are several."""
        regs = self.register_windows()
        return self.type if len(regs) <= 1 else f"{self.type}_{window.name}"


class Catalog:
    """All block types, by name. Immutable after load()."""

    def __init__(self, blocks: Dict[str, Block], hls_control: Tuple[str, ...] = ()):
        self.blocks = dict(sorted(blocks.items()))
        self.hls_control = hls_control   # the registers gen/schema/hls.yaml gives every hls block

    def hls_control_window(self) -> Optional[Window]:
        """The ap_ctrl_hs block and WIDTH/HEIGHT, identical in every hls type's window."""
        block = next((b for b in self if b.kind == "hls"), None)
        if block is None:
            return None
        w = block.windows[0]
        return Window(name=w.name, base_param=w.base_param, size=w.size, c_prefix="HLS",
                      registers=tuple(r for r in w.registers if r.name in self.hls_control))

    def get(self, name: str) -> Optional[Block]:
        return self.blocks.get(name)

    def __iter__(self):
        return iter(self.blocks.values())

    def files(self) -> List[str]:
        return [b.file for b in self]


def default_reads(params: Dict[str, Dict[str, Any]], name: str) -> List[str]:
    """The parameters the expression default of `name` reads."""
    text = params[name].get("default_expr")
    return sorted(expr.names_in(text) & params.keys()) if text is not None else []


def default_cycle(params: Dict[str, Dict[str, Any]]) -> List[str]:
    """Expression defaults that read each other in a circle, e.g. [a, b, a]; [] if none."""
    state: Dict[str, str] = {}
    trail: List[str] = []

    def visit(name: str) -> List[str]:
        state[name] = "open"
        trail.append(name)
        for dep in default_reads(params, name):
            if state.get(dep) == "open":
                return trail[trail.index(dep):] + [dep]
            found = visit(dep) if dep not in state else []
            if found:
                return found
        trail.pop()
        state[name] = "done"
        return []

    for name in params:
        found = visit(name) if name not in state else []
        if found:
            return found
    return []


def load(directory: str = BLOCKS_DIR) -> Catalog:
    errors = Errors()
    hls = load_file(HLS_FILE, os.path.relpath(HLS_FILE))
    blocks: Dict[str, Block] = {}
    for name in sorted(os.listdir(directory)):
        if not name.endswith(".yaml"):
            continue
        path = os.path.join(directory, name)
        node = load_file(path, os.path.relpath(path))
        block = _Loader(node, hls, errors).block(path)
        if block is None:
            continue
        if block.type != name[:-5]:
            errors.add(node.loc, "type", f"type '{block.type}' must match the file name '{name}'")
        blocks[block.type] = block
    _check_prefixes(blocks, errors)
    errors.raise_if_any()
    hls_plain = hls.plain()
    control = tuple(r["name"] for r in hls_plain["registers"] + hls_plain["leading_registers"])
    return Catalog(blocks, control)


class _Loader:
    """Builds one Block from its YAML node, recording every problem in errors."""

    def __init__(self, node: Node, hls: Node, errors: Errors):
        self.node, self.hls, self.errors = node, hls, errors
        self.params: Dict[str, Dict[str, Any]] = {}

    def err(self, loc: Loc, path: str, message: str) -> None:
        self.errors.add(loc, path, message)

    def block(self, path: str) -> Optional[Block]:
        node = self.node
        if node.kind != "map":
            self.err(node.loc, "", "a catalog entry must be a map")
            return None
        for key in node.value:
            if key not in BLOCK_KEYS:
                self.err(node.key_loc(key), key, f"unknown key '{key}'{did_you_mean(key, BLOCK_KEYS)}")
        type_name = self._str(node, "type", required=True)
        kind = self._str(node, "kind", required=True)
        if type_name and not TYPE_NAME.match(type_name):
            self.err(node.get("type").loc, "type", "type names are lower_case identifiers")
        if kind and kind not in KINDS:
            self.err(node.get("kind").loc, "kind", f"unknown kind '{kind}' (one of {', '.join(KINDS)})")
        if not type_name or not kind:
            return None
        is_hls = kind == "hls"
        params, param_locs = self._params(is_hls)
        self.params = params
        block = Block(type=type_name, kind=kind, description=self._str(node, "description") or "",
                      file=path, params=params, param_locs=param_locs,
                      windows=self._windows(is_hls, params), streams=self._streams(params),
                      interrupts=self._interrupts(is_hls, params), checks=self._checks(params),
                      derived=self._derived(params))
        self._resources(block)
        if is_hls:
            self._latency_param(block)
            block.rtl_datapath = self._datapath()
        return block

    def _datapath(self) -> str:
        """`rtl_datapath: NAME` picks gen/templates/datapath/NAME.v.j2 as the RTL core."""
        name = self._str(self.node, "rtl_datapath")
        if name is None:
            return ""
        # `placeholder` is the default core and `_*` are fragments the datapaths include.
        known = sorted(f[:-5] for f in os.listdir(DATAPATH_DIR)
                       if f.endswith(".v.j2") and TYPE_NAME.match(f[:-5]) and f[:-5] != "placeholder")
        if name not in known:
            self.err(self.node.get("rtl_datapath").loc, "rtl_datapath",
                     f"no datapath template '{name}' (gen/templates/datapath/: {', '.join(known)})")
            return ""
        return name

    def _latency_param(self, block: Block) -> None:
        """Every HLS block takes a per-instance `latency`: the pipeline depth from its
        synthesis report, defaulting to the catalog's formula."""
        if "latency" in block.params:
            self.err(block.param_locs["latency"], "params.latency",
                     "'latency' is implicit for hls blocks (the catalog key `latency` is its default)")
            return
        formula = block.latency if block.latency else 1
        spec: Dict[str, Any] = {"type": "int", "min": 0, "max": 1000000,
                                "description": f"pipeline depth in cycles, e.g. from the HLS synthesis "
                                               f"report (default: the catalog formula {formula})"}
        spec["default" if isinstance(formula, int) else "default_expr"] = formula
        block.params["latency"] = spec
        node = self.node.get("latency")
        block.param_locs["latency"] = node.loc if node is not None else self.node.loc

    def _str(self, node: Node, key: str, required: bool = False) -> Optional[str]:
        child = node.get(key)
        if child is None:
            if required:
                self.err(node.loc, key, f"missing required key '{key}'")
            return None
        if child.kind != "scalar" or not isinstance(child.value, str):
            self.err(child.loc, key, "expected a string")
            return None
        return child.value

    # -- parameters ---------------------------------------------------------
    def _params(self, is_hls: bool) -> Tuple[Dict[str, Dict[str, Any]], Dict[str, Loc]]:
        sources = ([self.hls.get("params")] if is_hls else []) + [self.node.get("params")]
        params: Dict[str, Dict[str, Any]] = {}
        locs: Dict[str, Loc] = {}
        for src in sources:
            if src is None:
                continue
            for name, spec_node in src.value.items():
                if name in params and self._own_default(name, spec_node, params):
                    continue
                if name in params:
                    self.err(src.key_loc(name), f"params.{name}", f"parameter '{name}' defined twice")
                    continue
                spec = self._param_spec(name, spec_node)
                if spec is not None:
                    params[name], locs[name] = spec, spec_node.loc
        for name, spec in params.items():
            self._param_default(name, spec, params, locs[name])
        cycle = default_cycle(params)
        if cycle:
            self.err(locs[cycle[0]], f"params.{cycle[0]}.default",
                     f"the expression defaults read each other in a circle: {' -> '.join(cycle)}")
        return params, locs

    def _own_default(self, name: str, node: Node, params: Dict[str, Dict[str, Any]]) -> bool:
        """An entry may give a parameter of gen/schema/hls.yaml its own default
        (e.g. ii: {default: "ndisp // parallel_units"}): {default[, description]} only."""
        if node.kind != "map" or "default" not in node.value or set(node.value) - {"default", "description"}:
            return False
        spec = dict(params[name])
        spec.pop("default_expr", None)
        spec.update(node.plain())
        params[name] = spec
        return True

    def _param_spec(self, name: str, node: Node) -> Optional[Dict[str, Any]]:
        path = f"params.{name}"
        if node.kind != "map":
            self.err(node.loc, path, "a parameter is a map {type, default, ...}")
            return None
        spec = node.plain()
        for key in spec:
            if key not in PARAM_SPEC_KEYS:
                self.err(node.key_loc(key), f"{path}.{key}",
                         f"unknown key '{key}'{did_you_mean(key, PARAM_SPEC_KEYS)}")
        if spec.get("type") not in SCALAR_TYPES:
            self.err(node.loc, f"{path}.type", f"unknown parameter type '{spec.get('type')}'")
            return None
        if spec["type"] == "irq":   # device interrupts are GIC-400 SPIs: IDs 32..191
            spec.setdefault("min", 32)
            spec.setdefault("max", 191)
        if spec["type"] == "enum" and not spec.get("values"):
            self.err(node.loc, f"{path}.values", "an enum needs values")
            return None
        return spec

    def _param_default(self, name: str, spec: Dict[str, Any], params: Dict[str, Any], loc: Loc) -> None:
        """A default is a literal checked like a config value, or an expression over params."""
        if "default" not in spec:
            return
        raw = spec["default"]
        try:
            convert(spec, raw)
        except ValueError:
            if isinstance(raw, str) and spec["type"] not in ("string", "enum"):
                try:
                    unknown = expr.names_in(raw) - set(params)
                except expr.ExprError as exc:
                    self.err(loc, f"params.{name}.default", str(exc))
                    return
                if not unknown:
                    spec["default_expr"] = raw
                    del spec["default"]
                    return
        probe = Errors()
        check_value(spec, Node("scalar", raw, loc), f"params.{name}.default", probe)
        self.errors.items.extend(probe.items)

    # -- registers ----------------------------------------------------------
    def _windows(self, is_hls: bool, params: Dict[str, Any]) -> List[Window]:
        if is_hls:
            return [self._hls_window()]
        node = self.node.get("windows")
        if node is None:
            return []
        windows = []
        for i, wnode in enumerate(node.value):
            path = f"windows[{i}]"
            w = wnode.plain()
            base = w.get("base")
            if base not in params or params[base]["type"] != "address":
                self.err(wnode.loc, f"{path}.base", f"base must name an address parameter, got '{base}'")
            size = w.get("size")
            if isinstance(size, str) and size in params:
                size_value: Any = size
            else:
                try:
                    size_value = convert({"type": "size"}, size)
                except ValueError as exc:
                    self.err(wnode.loc, f"{path}.size", str(exc))
                    size_value = 4096
            regs = self._registers(wnode.get("registers"), f"{path}.registers", size_value)
            prefix = w.get("c_prefix", "")
            if regs and not C_NAME.match(str(prefix)):
                self.err(wnode.loc, f"{path}.c_prefix", "a window with registers needs an UPPER_CASE c_prefix")
            consts = self._constants()
            reserved = w.get("reserved", "error")
            if reserved not in RESERVED_MODES:
                self.err(wnode.loc, f"{path}.reserved",
                         f"unknown reserved mode '{reserved}' (one of {', '.join(RESERVED_MODES)})")
            windows.append(Window(name=w.get("name", "regs"), base_param=base, size=size_value,
                                  c_prefix=str(prefix), registers=regs, memory=w.get("memory", ""),
                                  constants=consts, reserved=str(reserved)))
        return windows

    def _hls_window(self) -> Window:
        """ap_ctrl_hs block + WIDTH/HEIGHT + the entry's own registers at 8-byte slots."""
        hls = self.hls.plain()
        own = self.node.get("registers")
        slot_nodes = list(self.hls.get("leading_registers").value) + (list(own.value) if own else [])
        slots = []
        for i, rnode in enumerate(slot_nodes):
            if rnode.kind == "map" and "offset" not in rnode.value:
                offset = hls["param_base"] + i * hls["param_stride"]
                rnode = Node("map", dict(rnode.value, offset=Node("scalar", offset, rnode.loc)),
                             rnode.loc, rnode.key_locs)
            slots.append(rnode)
        fixed = list(self.hls.get("registers").value)
        all_regs = Node("list", fixed + slots, self.node.loc)
        size = convert({"type": "size"}, hls["window"]["size"])
        regs = self._registers(all_regs, "registers", size)
        prefix = self._str(self.node, "c_prefix", required=True) or "X"
        if not C_NAME.match(prefix):
            self.err(self.node.get("c_prefix").loc, "c_prefix", "c_prefix must be UPPER_CASE")
        return Window(name=hls["window"]["name"], base_param=hls["window"]["base"], size=size,
                      c_prefix=prefix, registers=regs, constants=self._constants())

    def _constants(self) -> Tuple[Tuple[str, int], ...]:
        """The type's `constants` (soc.h <C_PREFIX>_<NAME>, regs::<type>::<name>)."""
        return tuple((k, int(v)) for k, v in (self.node.plain().get("constants") or {}).items())

    def _registers(self, node: Optional[Node], path: str, size: Any) -> Tuple[Register, ...]:
        if node is None:
            return ()
        regs: List[Register] = []
        for i, rnode in enumerate(node.value):
            reg = self._register(rnode, f"{path}[{i}]", size)
            if reg is not None:
                self._check_overlap(reg, regs, rnode, f"{path}[{i}]")
                regs.append(reg)
        return tuple(sorted(regs, key=lambda r: r.offset))

    def _register(self, node: Node, path: str, size: Any) -> Optional[Register]:
        r = node.plain()
        name = r.get("name")
        if not isinstance(name, str) or not C_NAME.match(name):
            self.err(node.loc, f"{path}.name", f"register names are UPPER_CASE identifiers, got '{name}'")
            return None
        path = f"{path}({name})"
        unknown = set(r) - {"name", "offset", "reset", "access", "fields", "count", "stride", "description"}
        for key in sorted(unknown):
            self.err(node.key_loc(key), f"{path}.{key}", f"unknown key '{key}'")
        offset, count, stride = r.get("offset"), r.get("count", 1), r.get("stride", 4)
        reset, access = r.get("reset", 0), r.get("access", "rw")
        reset_param = ""
        if isinstance(reset, str):   # a register that resets to an instance parameter
            spec = self.params.get(reset)
            if spec is None or spec["type"] != "int" or not isinstance(spec.get("default"), int):
                hint = "" if spec is not None else did_you_mean(reset, self.params)
                self.err(node.loc, f"{path}.reset", f"reset '{reset}' is not an integer parameter with a literal "
                         f"default{hint}")
                return None
            reset_param, reset = reset, spec["default"]
        if not all(isinstance(v, int) and not isinstance(v, bool) for v in (offset, count, stride, reset)):
            self.err(node.loc, path, "offset, count, stride and reset must be integers")
            return None
        if offset % 4 or stride % 4 or stride < 4 or count < 1:
            self.err(node.loc, path, "offset and stride must be multiples of 4 (stride >= 4), count >= 1")
            return None
        if isinstance(size, int) and offset + (count - 1) * stride + 4 > size:
            self.err(node.loc, path, f"register ends beyond the {size:#x}-byte window")
        if access not in ACCESS_MODES:
            self.err(node.loc, f"{path}.access", f"unknown access '{access}' (one of {', '.join(ACCESS_MODES)})")
            return None
        fields = self._fields(node.get("fields"), path, access, name)
        owned = 0
        for f in fields:
            owned |= f.mask
        if reset & ~owned & 0xFFFFFFFF or reset >> 32:
            self.err(node.loc, f"{path}.reset", f"reset value {reset:#x} sets bits outside every field "
                     f"(mask {owned:#x})")
        return Register(name=name, offset=offset, reset=reset, fields=fields, count=count,
                        stride=stride, description=str(r.get("description", "")), reset_param=reset_param)

    def _fields(self, node: Optional[Node], path: str, access: str, reg_name: str) -> Tuple[Field, ...]:
        if node is None:   # no fields: the whole register is one field named like it
            return (Field(reg_name, 0, 31, access),)
        fields: List[Field] = []
        for i, fnode in enumerate(node.value):
            f = fnode.plain()
            fpath = f"{path}.fields[{i}]"
            name, bits, mode = f.get("name"), f.get("bits"), f.get("access", access)
            precedence = f.get("precedence", "")
            if not isinstance(name, str) or not C_NAME.match(name):
                self.err(fnode.loc, fpath, f"field names are UPPER_CASE identifiers, got '{name}'")
                continue
            msb_lsb = _parse_bits(bits)
            if msb_lsb is None:
                self.err(fnode.loc, f"{fpath}.bits", f"bits must be N or 'MSB:LSB' within 31..0, got '{bits}'")
                continue
            if mode not in ACCESS_MODES:
                self.err(fnode.loc, f"{fpath}.access", f"unknown access '{mode}' (one of {', '.join(ACCESS_MODES)})")
                continue
            if precedence not in ("",) + PRECEDENCES:
                self.err(fnode.loc, f"{fpath}.precedence",
                         f"precedence must be hw (hardware wins a same-cycle access) or sw, got '{precedence}'")
                continue
            new = Field(name, msb_lsb[1], msb_lsb[0], mode, str(f.get("description", "")), precedence)
            for old in fields:
                if old.name == name:
                    self.err(fnode.loc, fpath, f"field '{name}' defined twice")
                elif old.mask & new.mask:
                    self.err(fnode.loc, fpath, f"field '{name}' bits {new.msb}:{new.lsb} overlap "
                             f"field '{old.name}' bits {old.msb}:{old.lsb}")
            fields.append(new)
        return tuple(fields)

    def _check_overlap(self, reg: Register, regs: List[Register], node: Node, path: str) -> None:
        mine = _slots(reg)
        for other in regs:
            if other.name == reg.name:
                self.err(node.loc, path, f"register '{reg.name}' defined twice")
            elif mine & _slots(other):
                self.err(node.loc, path, f"register '{reg.name}' at {reg.offset:#x} overlaps "
                         f"register '{other.name}' at {other.offset:#x}")

    # -- streams, interrupts, checks, resources ----------------------------
    def _streams(self, params: Dict[str, Any]) -> List[StreamPort]:
        node = self.node.get("streams")
        ports: List[StreamPort] = []
        for i, snode in enumerate(node.value if node else []):
            s = snode.plain()
            name, direction, width = s.get("name"), s.get("dir"), s.get("width")
            path = f"streams[{i}]"
            prefix = {"in": "s_axis", "out": "m_axis"}.get(direction)
            if prefix is None:
                self.err(snode.loc, f"{path}.dir", f"dir must be in or out, got '{direction}'")
                continue
            if not isinstance(name, str) or not name.startswith(prefix):
                self.err(snode.loc, f"{path}.name", f"an '{direction}' stream is named {prefix}[_*] (AMBA), got '{name}'")
                continue
            self._expr_ok(width, params, snode.loc, f"{path}.width")
            unknown = set(s) - {"name", "dir", "width", "carries", "max_value"}
            for key in sorted(unknown):
                self.err(snode.key_loc(key), f"{path}.{key}", f"unknown key '{key}'")
            carries = s.get("carries") or {}
            if not isinstance(carries, dict):
                self.err(snode.loc, f"{path}.carries", "carries is a map of name: expression")
                carries = {}
            for key, text in carries.items():
                self._expr_ok(text, params, snode.loc, f"{path}.carries.{key}")
            if s.get("max_value") is not None:
                self._expr_ok(s["max_value"], params, snode.loc, f"{path}.max_value")
            ports.append(StreamPort(name, direction, width, tuple(sorted(carries.items())), s.get("max_value")))
        return ports

    def _interrupts(self, is_hls: bool, params: Dict[str, Any]) -> List[Tuple[str, str]]:
        srcs = [self.hls.get("interrupts")] if is_hls else [self.node.get("interrupts")]
        result = []
        for src in srcs:
            for inode in (src.value if src else []):
                i = inode.plain()
                if params.get(i.get("param"), {}).get("type") != "irq":
                    self.err(inode.loc, "interrupts", f"'{i.get('param')}' is not an irq parameter")
                    continue
                result.append((i["name"], i["param"]))
        return result

    def _checks(self, params: Dict[str, Any]) -> List[Dict[str, str]]:
        node = self.node.get("checks")
        checks = []
        for i, cnode in enumerate(node.value if node else []):
            c = cnode.plain()
            if c.get("key") not in params or not self._expr_ok(c.get("expr"), params, cnode.loc, f"checks[{i}]"):
                self.err(cnode.loc, f"checks[{i}]", "a check needs key (a parameter), expr and message")
                continue
            checks.append({"key": c["key"], "expr": c["expr"], "message": str(c.get("message", c["expr"]))})
        return checks

    def _derived(self, params: Dict[str, Any]) -> List[Tuple[str, str, str]]:
        """Per-instance constants computed from the parameters (soc.h SOC_<INST>_<NAME>)."""
        node = self.node.get("derived")
        result = []
        for i, dnode in enumerate(node.value if node else []):
            d = dnode.plain()
            name = d.get("name")
            if not isinstance(name, str) or not C_NAME.match(name):
                self.err(dnode.loc, f"derived[{i}].name", f"derived names are UPPER_CASE identifiers, got '{name}'")
                continue
            if name.lower() in params:
                self.err(dnode.loc, f"derived[{i}].name", f"'{name}' would repeat the macro of parameter '{name.lower()}'")
                continue
            if self._expr_ok(d.get("expr"), params, dnode.loc, f"derived[{i}].expr"):
                result.append((name, d["expr"], str(d.get("description", ""))))
        return result

    def _resources(self, block: Block) -> None:
        node = self.node
        res = node.get("resources")
        plain = res.plain() if res else {}
        for i, lb in enumerate(plain.get("line_buffers") or []):
            for key in ("rows", "depth", "bits", "count"):
                if key in lb or key != "count":
                    self._expr_ok(lb.get(key), block.params, res.loc, f"resources.line_buffers[{i}].{key}")
            block.line_buffers.append(LineBuffer(lb.get("name", f"lb{i}"), lb.get("rows"), lb.get("depth"),
                                                 lb.get("bits"), lb.get("count", 1)))
        for key in ("lut", "ff", "dsp"):
            if key in plain and self._expr_ok(plain[key], block.params, res.loc, f"resources.{key}"):
                block.formulas[key] = plain[key]
        if node.get("latency") is not None:
            block.latency = node.get("latency").value
            self._expr_ok(block.latency, block.params, node.get("latency").loc, "latency")
        wg = node.get("window_generator")
        if wg is not None:
            block.window_generator = wg.plain()
            for key in ("size", "bits"):
                self._expr_ok(block.window_generator.get(key), block.params, wg.loc, f"window_generator.{key}")

    def _expr_ok(self, text: Any, params: Dict[str, Any], loc: Loc, path: str) -> bool:
        if isinstance(text, int) and not isinstance(text, bool):
            return True
        if not isinstance(text, str):
            self.err(loc, path, f"expected an expression, got '{text}'")
            return False
        try:
            unknown = expr.names_in(text) - set(params)
        except expr.ExprError as exc:
            self.err(loc, path, str(exc))
            return False
        if unknown:
            self.err(loc, path, f"expression '{text}' uses unknown parameter '{sorted(unknown)[0]}'")
            return False
        return True


def _check_prefixes(blocks: Dict[str, Block], errors: Errors) -> None:
    """c_prefix names the soc.h macros, so two windows may not share one."""
    owners: Dict[str, str] = {}
    for block in blocks.values():
        for w in block.register_windows():
            if w.c_prefix in owners:
                errors.add(Loc(os.path.relpath(block.file), 1, 1), "c_prefix",
                           f"c_prefix {w.c_prefix} is already used by {owners[w.c_prefix]}")
            owners[w.c_prefix] = block.type


def _parse_bits(bits: Any) -> Optional[Tuple[int, int]]:
    """'7:0' -> (7, 0); 4 -> (4, 4); None when malformed or outside 31..0."""
    if isinstance(bits, int) and not isinstance(bits, bool):
        msb = lsb = bits
    elif isinstance(bits, str) and re.match(r"^\d+:\d+$", bits):
        msb, lsb = (int(x) for x in bits.split(":"))
    else:
        return None
    return (msb, lsb) if 31 >= msb >= lsb >= 0 else None


def _slots(reg: Register) -> set:
    return {reg.offset + i * reg.stride + b for i in range(reg.count) for b in range(0, 4, 4)}
