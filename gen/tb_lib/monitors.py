"""Passive protocol monitors: they only sample, and fail the test at a violation.

Every rising clock edge after reset, each VALID/READY channel must have VALID and
READY at 0 or 1 (no X or Z), a payload without X while VALID, and once VALID is
up without READY, VALID held and the payload unchanged until the handshake.
"""
import logging
import warnings

import cocotb
from cocotb.triggers import RisingEdge


class ProtocolError(AssertionError):
    pass


class Channel:
    """One VALID/READY channel: `payload` names the signals that must stay stable."""

    def __init__(self, dut, name, valid, ready, payload):
        self.name = name
        self.valid, self.ready = getattr(dut, valid), getattr(dut, ready)
        self.payload = [(p, getattr(dut, p)) for p in payload if hasattr(dut, p)]
        self.waiting = None          # payload of a beat offered and not yet taken
        self.beats = 0
        self.first_valid = None      # cycle of the first VALID
        self.first_beat = None       # cycle of the first handshake
        self.on_beat = None          # callback(cycle, {signal: int})

    def sample(self, cycle):
        v, r = self.valid.value, self.ready.value
        if not (v.is_resolvable and r.is_resolvable):
            raise ProtocolError(f"{self.name}: VALID={v} READY={r} at cycle {cycle}")
        valid, ready = int(v), int(r)
        if self.waiting is not None and not valid:
            raise ProtocolError(f"{self.name}: VALID dropped before READY at cycle {cycle}")
        if not valid:
            return
        values = {}
        for name, handle in self.payload:
            x = handle.value
            if not x.is_resolvable:
                raise ProtocolError(f"{self.name}: {name}={x} while VALID at cycle {cycle}")
            values[name] = int(x)
        if self.waiting is not None and values != self.waiting:
            raise ProtocolError(f"{self.name}: payload changed while VALID && !READY at cycle {cycle}: "
                                f"{self.waiting} -> {values}")
        if self.first_valid is None:
            self.first_valid = cycle
        if ready:
            self.waiting = None
            if self.first_beat is None:
                self.first_beat = cycle
            self.beats += 1
            if self.on_beat is not None:
                self.on_beat(cycle, values)
        else:
            self.waiting = values


class Monitor:
    """Samples its channels at every rising edge of `clock` while `reset_n` is high."""

    def __init__(self, clock, reset_n, channels):
        self.clock, self.reset_n, self.channels = clock, reset_n, channels
        self.cycle = 0
        self.task = cocotb.start_soon(self._run())

    async def _run(self):
        edge = RisingEdge(self.clock)
        while True:
            await edge
            self.cycle += 1
            rst = self.reset_n.value
            if rst.is_resolvable and int(rst):
                for ch in self.channels:
                    ch.sample(self.cycle)


def quiet(dut):
    """cocotbext-axi logs every transfer at INFO: keep its warnings only, and not
    the deprecation notes of the cocotb API it still calls (task.kill, event.data)."""
    warnings.filterwarnings("ignore", category=DeprecationWarning, module=r"cocotbext\.axi")
    logging.getLogger(f"cocotb.{dut._name}").setLevel(logging.WARNING)


def axil_channels(dut, prefix):
    """The five channels of an AXI4-Lite slave port `prefix` (e.g. s_axi_control)."""
    p = prefix + "_"
    return [Channel(dut, f"{prefix}.{c}", f"{p}{c}valid", f"{p}{c}ready", [p + s for s in sigs])
            for c, sigs in (("aw", ("awaddr", "awprot")), ("w", ("wdata", "wstrb")), ("b", ("bresp",)),
                            ("ar", ("araddr", "arprot")), ("r", ("rdata", "rresp")))]


def axis_channel(dut, prefix):
    """An AXI4-Stream port `prefix` (e.g. m_axis): tdata and the sideband it has."""
    return Channel(dut, prefix, f"{prefix}_tvalid", f"{prefix}_tready",
                   [f"{prefix}_{s}" for s in ("tdata", "tlast", "tuser", "tkeep", "tid", "tdest")])
