"""The ap_ctrl_hs bench of one hls block instance, on its AXI4-Lite control and streams.

Two frames, the second with random valid gaps on the inputs and random
back-pressure on the outputs (seeded), then frames back to back (AUTO_RESTART)
while CTRL is read without a pause: every AP_DONE must reach a read, even one set
in the cycle a read is accepted. Checked: AP_IDLE after reset, AP_START held
until ap_ready and self-cleared, AP_DONE clear-on-read, ISR toggle-on-write, the
interrupt, tlast/tuser framing and the beat count of every output, the response
at an unmapped offset and the first-output latency (LATENCY plus the datapath's
look-ahead); the protocol monitors watch every port throughout.
"""
import random

import cocotb
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, RisingEdge
from cocotbext.axi import (AxiLiteBus, AxiLiteMaster, AxiStreamBus, AxiStreamFrame, AxiStreamSink,
                           AxiStreamSource)

from .monitors import Monitor, quiet, axil_channels, axis_channel
from .regmodel import OKAY, SLVERR
from .regs_bench import read, write

CLOCK_NS = 10
IRQ_TIMEOUT = 20000
AP_START, AP_DONE, AP_IDLE, AP_READY, AUTO_RESTART = 0x1, 0x2, 0x4, 0x8, 0x80


class Pulse:
    """The first cycle a 1-bit signal is high (a source block's internal beat)."""

    def __init__(self, handle):
        self.handle, self.first = handle, None

    def sample(self, cycle):
        if self.first is None and self.handle.value.is_resolvable and int(self.handle.value):
            self.first = cycle


class Bench:
    def __init__(self, dut, model, seed):
        self.dut, self.m, self.errors = dut, model, []
        quiet(dut)
        self.total = model["width"] * model["height"]
        self.rng = random.Random(seed)
        self.reg = model["offsets"]
        bus = AxiLiteBus.from_prefix(dut, "s_axi_control")
        self.master = AxiLiteMaster(bus, dut.ap_clk, dut.ap_rst_n, reset_active_level=False)
        # The sources drive tdata only with a beat; a datapath that registers tdata
        # whatever VALID says would carry the simulator's X into its output words.
        for n in model["ins"]:
            getattr(dut, f"{n}_tdata").value = 0
        # byte_lanes=1: a frame's items are whole beats (the streams have no tkeep).
        self.sources = [AxiStreamSource(AxiStreamBus.from_prefix(dut, n), dut.ap_clk, dut.ap_rst_n,
                                        reset_active_level=False, byte_lanes=1) for n in model["ins"]]
        self.sinks = [AxiStreamSink(AxiStreamBus.from_prefix(dut, n), dut.ap_clk, dut.ap_rst_n,
                                    reset_active_level=False, byte_lanes=1) for n in model["outs"]]
        self.ins = [axis_channel(dut, n) for n in model["ins"]]
        self.outs = [axis_channel(dut, n) for n in model["outs"]]
        for ch in self.outs:
            ch.on_beat = self._framing(ch)
        self.first_in = self.ins[0] if self.ins else Pulse(dut.beat_in)
        extra = [] if self.ins else [self.first_in]
        self.monitor = Monitor(dut.ap_clk, dut.ap_rst_n,
                               axil_channels(dut, "s_axi_control") + self.ins + self.outs + extra)
        self.dones = 0

    def _framing(self, ch):
        width, total = self.m["width"], self.total

        def check(cycle, values):
            n = ch.beats - 1
            want = (int(n % width == width - 1), int(n % total == 0))
            got = (values.get(f"{ch.name}_tlast"), values.get(f"{ch.name}_tuser"))
            if got != want and len(self.errors) < 20:
                self.errors.append(f"{ch.name} beat {n}: tlast/tuser {got}, expected {want}")
        return check

    def check(self, cond, message):
        if not cond:
            self.errors.append(message)

    async def rd(self, reg, expected=None, resp=OKAY):
        value, got = await read(self.master, self.reg[reg] if isinstance(reg, str) else reg)
        if reg == "CTRL" and value & AP_DONE:
            self.dones += 1
        if expected is not None:
            self.check((value, got) == (expected, resp),
                       f"read {reg}: 0x{value:08X}/{got}, expected 0x{expected:08X}/{resp}")
        return value

    async def wr(self, reg, data):
        got = await write(self.master, self.reg[reg], data, 0xF)
        self.check(got == [OKAY], f"write {reg} = 0x{data:X}: BRESP {got}")

    def send_frames(self, frames):
        for src, s in zip(self.sources, self.m["ins"]):
            mask = (1 << self.m["in_widths"][s]) - 1     # the beat index as data
            for _ in range(frames):
                src.send_nowait(AxiStreamFrame([i & mask for i in range(self.total)]))

    def noisy(self):
        """Random valid gaps on every input, random back-pressure on every output."""
        for port in self.sources + self.sinks:
            rng = random.Random(self.rng.random())
            port.set_pause_generator(iter(lambda r=rng: r.random() < 0.5, None))

    def out_beats(self):
        return [ch.beats for ch in self.outs]

    async def wait_irq(self):
        for _ in range(IRQ_TIMEOUT):
            if int(self.dut.interrupt.value):
                return
            await RisingEdge(self.dut.ap_clk)
        self.errors.append(f"no interrupt within {IRQ_TIMEOUT} cycles")


async def control_and_streams(dut, model, seed=1):
    cocotb.start_soon(Clock(dut.ap_clk, CLOCK_NS, unit="ns").start())
    dut.ap_rst_n.value = 0
    b = Bench(dut, model, seed)
    total, polled = b.total, model["polled_frames"]
    await ClockCycles(dut.ap_clk, 3)
    dut.ap_rst_n.value = 1
    await b.rd("CTRL", AP_IDLE)
    await b.wr("WIDTH", model["width"])
    await b.wr("HEIGHT", model["height"])
    await b.wr("IER", 0x1)
    await b.wr("GIE", 0x1)
    b.send_frames(1)
    await b.wr("CTRL", AP_START)
    await b.rd("CTRL", AP_START)                     # busy; AP_START stays set until ap_ready
    await b.wait_irq()
    first_out = min(ch.first_valid for ch in b.outs if ch.first_valid is not None) \
        if any(ch.first_valid is not None for ch in b.outs) else None
    first_in = b.first_in.first_beat if b.ins else b.first_in.first
    b.check(first_out is not None and first_in is not None and first_out - first_in == model["lag"] + model["latency"],
            f"first output {first_out} after first input {first_in}, expected {model['lag'] + model['latency']} later")
    b.check(b.out_beats() == [total] * len(b.outs), f"output beats {b.out_beats()}, expected {total} each")
    await b.rd("CTRL", AP_DONE | AP_IDLE | AP_READY)
    await b.rd("CTRL", AP_IDLE | AP_READY)           # AP_DONE cleared by the read, AP_START by ap_ready
    await b.rd("ISR", 0x1)
    await b.wr("ISR", 0x1)                           # toggle it off
    await b.rd("ISR", 0x0)
    await b.rd("CTRL", AP_IDLE | AP_READY)           # AP_START cleared itself at ap_ready
    b.check(int(dut.interrupt.value) == 0, "interrupt still high after the ISR toggle")
    b.noisy()                                        # second frame: random valid gaps and back-pressure
    b.send_frames(1)
    await b.wr("CTRL", AP_START)
    await b.wait_irq()
    b.check(b.out_beats() == [2 * total] * len(b.outs), f"output beats {b.out_beats()} after frame 2")
    await b.rd(model["unmapped"], 0, OKAY if model["raz_wi"] else SLVERR)
    await b.rd("CTRL", AP_DONE | AP_IDLE | AP_READY)  # frame 2's AP_DONE, read away
    b.dones = 0
    b.send_frames(polled + 1)                        # one frame more for the one in flight at the stop
    await b.wr("CTRL", AP_START | AUTO_RESTART)
    for _ in range(polled * total * 40):
        if b.outs[0].beats >= (2 + polled) * total:
            break
        await b.rd("CTRL")
    await b.wr("CTRL", 0)                            # stop after the frame in flight
    ctrl = 0
    for _ in range(IRQ_TIMEOUT):
        ctrl = await b.rd("CTRL")
        if ctrl & AP_IDLE:
            break
    frames = b.outs[0].beats // total - 2
    b.check(ctrl & AP_IDLE and frames >= polled, f"not idle after the stop ({frames} frames out)")
    b.check(b.dones == frames, f"{b.dones} AP_DONE read for {frames} frames")
    b.check(b.out_beats() == [b.outs[0].beats] * len(b.outs), f"output beats differ: {b.out_beats()}")
    assert not b.errors, "\n".join(b.errors)
