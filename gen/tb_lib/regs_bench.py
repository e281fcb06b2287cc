"""Tests of one register-file module (<block>_regs) on its own bus.

`model` is the JSON the generator writes into the bench: the elements with their
reset value and access masks from the catalog, the registers' element counts, and
whether the window reads unmapped offsets as zero (raz_wi). Expectations come
from regmodel, never from the RTL.
"""
import random

import cocotb
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, FallingEdge, RisingEdge
from cocotbext.axi import AxiLiteBus, AxiLiteMaster

from .monitors import Monitor, quiet, axil_channels
from .regmodel import register_ops, same_cycle_ops

CLOCK_NS = 10


def byte_ranges(strb):
    """Contiguous runs of set bits of a byte strobe: [(first byte, bytes)]."""
    runs, i = [], 0
    while i < 4:
        if strb >> i & 1:
            j = i
            while j < 4 and strb >> j & 1:
                j += 1
            runs.append((i, j - i))
            i = j
        else:
            i += 1
    return runs


async def write(master, offset, data, strb):
    """One transfer per contiguous strobe run; returns the responses."""
    resps = []
    for first, n in byte_ranges(strb):
        chunk = (data >> (8 * first) & ((1 << (8 * n)) - 1)).to_bytes(n, "little")
        resps.append(int((await master.write(offset + first, chunk)).resp))
    return resps


async def read(master, offset):
    r = await master.read(offset, 4)
    return int.from_bytes(r.data, "little"), int(r.resp)


async def start(dut, model, seed):
    """Clock, reset, a master under random back-pressure and the bus monitor."""
    cocotb.start_soon(Clock(dut.s_axi_aclk, CLOCK_NS, unit="ns").start())
    for r in model["registers"]:
        getattr(dut, f"{r['name']}_hw_set").value = 0
        getattr(dut, f"{r['name']}_hw_clr").value = 0
    dut.s_axi_aresetn.value = 0
    quiet(dut)
    master = AxiLiteMaster(AxiLiteBus.from_prefix(dut, "s_axi"), dut.s_axi_aclk, dut.s_axi_aresetn,
                           reset_active_level=False)
    rng = random.Random(seed)
    # The master's ready on B and R: random stalls exercise the slave's holding of BVALID/RVALID.
    master.write_if.b_channel.set_pause_generator(iter(lambda: rng.random() < 0.4, None))
    master.read_if.r_channel.set_pause_generator(iter(lambda: rng.random() < 0.4, None))
    monitor = Monitor(dut.s_axi_aclk, dut.s_axi_aresetn, axil_channels(dut, "s_axi"))
    await ClockCycles(dut.s_axi_aclk, 3)
    dut.s_axi_aresetn.value = 1
    await ClockCycles(dut.s_axi_aclk, 2)
    return master, monitor


async def every_register(dut, model, seed=1):
    """Reset values, rw read-back, ro unchanged, wo reads 0, w1c/w1s/tow, rc, byte
    strobes and the response at an offset without a register."""
    master, monitor = await start(dut, model, seed)
    errors = []
    for kind, off, data, strb, expected, resp in register_ops(model):
        if kind == "wr":
            got = await write(master, off, data, strb)
            if any(g != resp for g in got):
                errors.append(f"write 0x{off:X} = 0x{data:08X}/{strb:X}: BRESP {got}, expected {resp}")
        else:
            value, got = await read(master, off)
            if (value, got) != (expected, resp):
                errors.append(f"read 0x{off:X}: 0x{value:08X}/{got}, expected 0x{expected:08X}/{resp}")
    assert not errors, "\n".join(errors)
    assert monitor.cycle > 0


async def drive_hardware(dut, arm):
    """At every falling edge (the pulses are settled mid-cycle) the armed register's
    hw_set/hw_clr carry its armed bits while its _rd or _wr pulse is up: the
    hardware event lands in the cycle the bus access is accepted."""
    fall = FallingEdge(dut.s_axi_aclk)
    while True:
        await fall
        if arm:
            n = arm["reg"]
            pulse = int(getattr(dut, f"{n}_rd").value) | int(getattr(dut, f"{n}_wr").value)
            getattr(dut, f"{n}_hw_set").value = arm["set"] if pulse else 0
            getattr(dut, f"{n}_hw_clr").value = arm["clr"] if pulse else 0


async def same_cycle_precedence(dut, model, seed=2):
    """A hardware set/clear in the cycle a read or write is accepted, on every element:
    hw-first fields keep the hardware change, sw-first fields the bus's."""
    master, monitor = await start(dut, model, seed)
    arm = {}
    cocotb.start_soon(drive_hardware(dut, arm))
    errors = []
    for e, op, data, hw_set, hw_clr, got, after in same_cycle_ops(model):
        shift = 32 * e["index"]
        arm.update(reg=e["reg"], set=hw_set << shift, clr=hw_clr << shift)
        if op == "rd":
            value, _ = await read(master, e["offset"])
            if value != got:
                errors.append(f"{e['label']}: read with hw set {hw_set:X}/clr {hw_clr:X}: "
                              f"0x{value:08X}, expected 0x{got:08X}")
        else:
            await write(master, e["offset"], data, 0xF)
        arm.clear()
        getattr(dut, f"{e['reg']}_hw_set").value = 0
        getattr(dut, f"{e['reg']}_hw_clr").value = 0
        await RisingEdge(dut.s_axi_aclk)
        value, _ = await read(master, e["offset"])
        if value != after:
            errors.append(f"{e['label']}: after {op} 0x{data:08X} with hw set {hw_set:X}/clr {hw_clr:X}: "
                          f"0x{value:08X}, expected 0x{after:08X}")
    assert not errors, "\n".join(errors)
    assert monitor.cycle > 0
