"""The bench of a stream FIFO of pl_top (stereovp_axis_fifo, stereovp_axis_async_fifo).

The producer sends beat i = (data (i*37+11) mod 2^WIDTH, tlast at i%7 == 6 and at
the last beat, tuser at i%13 == 0) and the consumer expects beat i next, so a lost, duplicated or
reordered beat is a mismatch. Phases: random tvalid/tready (seeded); both sides
always ready (on one clock, or on the slower of two, a beat must move every
cycle); the consumer stalled (the FIFO must hold exactly its capacity: DEPTH, or
DEPTH + 1 for the asynchronous FIFO, whose output register holds a beat beyond
its DEPTH words); then a random drain. The asynchronous bench also checks that
each Gray pointer changes one bit per step. Protocol monitors watch both ports.
"""
import logging
import random

import cocotb
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, RisingEdge
from cocotbext.axi import AxiStreamBus, AxiStreamFrame, AxiStreamSink, AxiStreamSource

from .monitors import Monitor, axis_channel, quiet

RANDOM, OPEN, STALLED = 0, 1, 2
MEASURE = 300


def beat(i, width, n):
    """Beat i of n: the last one ends the bench's last (shorter) frame."""
    return (i * 37 + 11) % (1 << width), int(i % 7 == 6 or i == n - 1), int(i % 13 == 0)


class Fifo:
    def __init__(self, dut, m):
        self.dut, self.m, self.errors = dut, m, []
        self.capacity = m["depth"] + 1 if m["asynchronous"] else m["depth"]
        self.mode, self.bubbles = RANDOM, {"push": 0, "pop": 0}
        self.gray_steps = 0
        if m["asynchronous"]:
            self.s_clk, self.s_rst, self.m_clk, self.m_rst = dut.s_clk, dut.s_rst_n, dut.m_clk, dut.m_rst_n
        else:
            self.s_clk = self.m_clk = dut.clk
            self.s_rst = self.m_rst = dut.rst_n
        slow_is_m = m["m_half_ps"] >= m["s_half_ps"]
        self.slow = self.m_clk if m["asynchronous"] and slow_is_m else self.s_clk
        # On one clock both sides must move a beat every cycle; across two, the slower side.
        self.check = {"push": not m["asynchronous"] or not slow_is_m, "pop": not m["asynchronous"] or slow_is_m}

    def pauses(self, p, stalled_pause, seed):
        rng = random.Random(seed)
        while True:
            if self.mode == RANDOM:
                yield rng.randrange(100) >= p
            else:
                yield self.mode == STALLED and stalled_pause


async def gray_watch(bench, signal, name):
    prev = 0
    while True:
        await signal.value_change
        v = int(signal.value) if signal.value.is_resolvable else None
        if int(bench.dut_rst.value):
            if v is None or bin(v ^ prev).count("1") != 1:
                bench.errors.append(f"{name} Gray pointer {prev:b} -> {signal.value}")
            bench.gray_steps += 1
        prev = v or 0


async def fifo(dut, m):
    quiet(dut)
    b = Fifo(dut, m)
    n, width = m["beats"], m["width"]
    cocotb.start_soon(Clock(b.s_clk, 2 * m["s_half_ps"], unit="ps").start())
    if m["asynchronous"]:
        cocotb.start_soon(Clock(b.m_clk, 2 * m["m_half_ps"], unit="ps").start())
    for rst in {b.s_rst, b.m_rst}:
        rst.value = 0
    dut.s_axis_tdata.value, dut.s_axis_tvalid.value = 0, 0
    source = AxiStreamSource(AxiStreamBus.from_prefix(dut, "s_axis"), b.s_clk, b.s_rst,
                             reset_active_level=False, byte_lanes=1)
    sink = AxiStreamSink(AxiStreamBus.from_prefix(dut, "m_axis"), b.m_clk, b.m_rst,
                         reset_active_level=False, byte_lanes=1)
    source.set_pause_generator(b.pauses(m["p_valid"], False, m["seed"]))
    sink.set_pause_generator(b.pauses(m["p_ready"], True, m["seed"] * 7 + 3))
    push, pop = axis_channel(dut, "s_axis"), axis_channel(dut, "m_axis")

    def on_pop(cycle, values):
        want = beat(pop.beats - 1, width, n)
        got = (values["m_axis_tdata"], values["m_axis_tlast"], values["m_axis_tuser"])
        if got != want and len(b.errors) < 10:
            b.errors.append(f"beat {pop.beats - 1}: {got}, expected {want}")
        if push.beats - pop.beats > b.capacity:
            b.errors.append(f"{push.beats - pop.beats} beats inside a FIFO of {b.capacity}")

    pop.on_beat = on_pop
    Monitor(b.s_clk, b.s_rst, [push])
    Monitor(b.m_clk, b.m_rst, [pop])
    if m["asynchronous"]:
        b.dut_rst = b.m_rst
        cocotb.start_soon(gray_watch(b, dut.wgray, "write"))
        cocotb.start_soon(gray_watch(b, dut.rgray, "read"))
    for first in range(0, n, 7):
        frame = [beat(i, width, n) for i in range(first, min(first + 7, n))]
        source.send_nowait(AxiStreamFrame([d for d, _, _ in frame], tuser=[u for _, _, u in frame]))
    await ClockCycles(b.s_clk, 3)
    await ClockCycles(b.m_clk, 3)
    for rst in {b.s_rst, b.m_rst}:
        rst.value = 1
    await until(b.m_clk, lambda: pop.beats >= n // 2, n * 200)
    b.mode = OPEN
    await ClockCycles(b.slow, 4 * m["depth"] + 20)
    counters = [cocotb.start_soon(bubbles(b, b.s_clk, dut.s_axis_tvalid, dut.s_axis_tready, "push")),
                cocotb.start_soon(bubbles(b, b.m_clk, dut.m_axis_tvalid, dut.m_axis_tready, "pop"))]
    await ClockCycles(b.slow, MEASURE)
    for c in counters:
        c.cancel()
    if m["full_rate"] and (b.bubbles["push"] or b.bubbles["pop"]):
        b.errors.append(f"not one beat per cycle of the slower clock: {b.bubbles['push']} push and "
                        f"{b.bubbles['pop']} pop bubbles in {MEASURE}")
    b.mode = STALLED
    await ClockCycles(b.s_clk, 4 * m["depth"] + 20)
    await ClockCycles(b.m_clk, 8)
    if push.beats - pop.beats != b.capacity:
        b.errors.append(f"full at {push.beats - pop.beats} beats, expected {b.capacity}")
    b.mode = RANDOM
    await until(b.m_clk, lambda: pop.beats == n, n * 200)
    await ClockCycles(b.m_clk, 20)
    await ClockCycles(b.s_clk, 20)
    if push.beats != n or pop.beats != n or int(dut.m_axis_tvalid.value):
        b.errors.append(f"after the drain: sent {push.beats}, got {pop.beats}, tvalid {dut.m_axis_tvalid.value}")
    # Not the DUT's logger: quiet() keeps that one at WARNING.
    logging.getLogger("cocotb.stereovp_tb").info("beats %d gray_steps %d push_bubbles %d pop_bubbles %d", pop.beats,
                                                 b.gray_steps, b.bubbles["push"], b.bubbles["pop"])
    if m["asynchronous"] and m["full_rate"] and b.gray_steps != 2 * n:
        b.errors.append(f"{b.gray_steps} Gray pointer steps, expected {2 * n}")
    if not m["full_rate"]:
        assert b.bubbles["push"] > 0, "a FIFO below the minimum depth kept up with a full-rate producer"
    assert not b.errors, "\n".join(b.errors)


async def until(clock, done, cycles):
    for _ in range(cycles):
        if done():
            return
        await RisingEdge(clock)
    raise AssertionError(f"timeout after {cycles} cycles")


async def bubbles(b, clock, valid, ready, side):
    """Cycles of `side` without a handshake (both sides open)."""
    edge = RisingEdge(clock)
    while True:
        await edge
        if b.check[side] and not (int(valid.value) and int(ready.value)):
            b.bubbles[side] += 1
