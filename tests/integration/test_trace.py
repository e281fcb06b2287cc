"""trace.json against the trace-event format rules (the JSON Object Format of
Chrome's Trace Event Format, which Perfetto loads), and the tracks a reader of
the census pipeline's timeline expects: a process per subsystem, slices with
categories and arguments, counters, CPU running vs WFI, interrupt lines."""
import json
import os
import subprocess
from collections import defaultdict

import pytest

from conftest import BIN, FIRMWARE, ROOT
from test_census import SMALL, pair  # noqa: F401  (pair is a fixture)

CONFIG = "configs/census_640x480.yaml"
W, H = 96, 64
META = {"process_name", "process_sort_index", "thread_name", "thread_sort_index"}


def validate(events):
    """The format's rules for the phases we write; returns {(pid, tid): [slices]}."""
    threads, processes, slices = {}, {}, defaultdict(list)
    for e in events:
        assert e["ph"] in ("M", "X", "C"), e
        assert isinstance(e["pid"], int) and e["pid"] > 0, e
        if e["ph"] == "M":
            assert e["name"] in META and isinstance(e["args"], dict), e
            if e["name"] == "process_name":
                processes[e["pid"]] = e["args"]["name"]
            if e["name"] == "thread_name":
                threads[(e["pid"], e["tid"])] = e["args"]["name"]
        elif e["ph"] == "X":
            for key in ("cat", "tid", "name", "ts", "dur", "args"):
                assert key in e, (key, e)
            assert e["ts"] >= 0 and e["dur"] >= 0, e
            assert (e["pid"], e["tid"]) in threads, f"slice on an undeclared track: {e}"
            slices[(e["pid"], e["tid"])].append(e)
        else:
            assert isinstance(e["name"], str) and e["ts"] >= 0, e
            assert set(e["args"]) == {"value"} and isinstance(e["args"]["value"], (int, float)), e
    for track, items in slices.items():
        items.sort(key=lambda e: e["ts"])
        for a, b in zip(items, items[1:]):
            # Each track is one party doing one thing at a time (1 ps rounding of the us timestamps).
            assert a["ts"] + a["dur"] <= b["ts"] + 1e-6, f"overlap on {threads[track]}: {a} {b}"
    return processes, threads, slices


@pytest.fixture
def census_trace(stereovp, tmp_path, pair):
    left, right = pair
    trace = tmp_path / "trace.json"
    r = stereovp("run", CONFIG, "--load", f"{left}@left", "--load", f"{right}@right",
                 "--dump", f"disparity:{W}x{H}:pgm8@{tmp_path / 'd.pgm'}", "--trace", trace,
                 firmware="census_stereo", argv=SMALL)
    assert r.rc == 0, r.err
    return json.loads(trace.read_text())


def test_trace_follows_the_format_and_has_every_subsystem(census_trace):
    assert census_trace["displayTimeUnit"] == "ns"
    processes, threads, slices = validate(census_trace["traceEvents"])
    names = set(processes.values())
    for expected in ("CPU", "IRQ", "AXI-Stream FIFOs", "dma_left", "dma_right", "mean_left", "census_left",
                     "hamming", "lr_check", "median", "hp0", "hp1", "ddr"):
        assert expected in names, f"no process {expected}: {sorted(names)}"
    by_name = {(processes[pid], name): (pid, tid) for (pid, tid), name in threads.items()}
    cpu = [e["name"] for e in slices[by_name[("CPU", "core")]]]
    assert "running" in cpu and "WFI" in cpu, "the CPU's time is split into running and WFI"
    irq = slices[by_name[("IRQ", "122 dma_left.s2mm")]]
    assert len(irq) == 2 and all(e["name"] == "asserted" and e["cat"] == "irq" for e in irq), "one per frame"
    frames = slices[by_name[("mean_left", "frames")]]
    assert [e["args"]["frame"] for e in frames if e["name"] == "frame"] == [0, 1]
    bursts = slices[by_name[("hp0", "read")]]
    assert all({"address", "bytes", "wait_ps"} <= set(e["args"]) and e["cat"] == "bus" for e in bursts)
    assert sum(e["args"]["bytes"] for e in bursts) == 2 * W * H, "both frames' left image, every byte once"
    transfers = slices[by_name[("dma_left", "MM2S transfers")]]
    assert [e["args"]["bytes"] for e in transfers] == [W * H, W * H]


def test_trace_counters_bandwidth_fill_and_outstanding(census_trace):
    events = census_trace["traceEvents"]
    processes = {e["pid"]: e["args"]["name"] for e in events if e["ph"] == "M" and e["name"] == "process_name"}
    counters = defaultdict(list)
    for e in events:
        if e["ph"] == "C":
            counters[(processes[e["pid"]], e["name"])].append(e["args"]["value"])
    assert ("hp0", "read MB/s") in counters and ("ddr", "service MB/s") in counters
    # A port never carries more than width x clock: 128 bits at 250 MHz is 4000 MB/s.
    assert max(counters[("hp0", "read MB/s")]) <= 4000
    fill = counters[("AXI-Stream FIFOs", "dma_left.m_axis_mm2s->mean_left.s_axis fill bytes")]
    assert fill and min(fill) == 0
    outstanding = counters[("dma_left", "mm2s outstanding bursts")]
    assert max(outstanding) <= 4 and outstanding[-1] == 0, "at most `outstanding` in flight, none at the end"


def peak_rss_mb(args):
    """Runs stereovp; its own peak resident set (wait4 on that child alone)."""
    proc = subprocess.Popen([str(BIN), *map(str, args)], cwd=ROOT, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    assert proc.returncode == 0, proc.stderr.read().decode()
    return usage.ru_maxrss / 1024


def test_trace_is_written_while_running_in_bounded_memory(tmp_path):
    # The same 1 MiB loopback once and 32 times: the same memory touched, 32
    # times the bursts (each a slice on three tracks and counter samples).
    def traced(repeat):
        trace = tmp_path / f"loop{repeat}.json"
        rss = peak_rss_mb(["run", "configs/zu9eg.yaml", "--firmware", FIRMWARE / "dma_loopback_irq.elf",
                           "--trace", trace, "--", "--bytes", str(1 << 20), "--repeat", str(repeat)])
        return rss, trace
    small_rss, _ = traced(1)
    large_rss, large = traced(32)
    validate(json.loads(large.read_text())["traceEvents"])
    size_mb = large.stat().st_size / 1e6
    assert size_mb > 20, f"only {size_mb:.1f} MB: too small to tell"
    if os.environ.get("STEREOVP_SANITIZED") == "1":
        return  # ASan's quarantine keeps freed memory (up to 256 MB): peak RSS says nothing there
    # Held in memory, even at 40 bytes a slice, the events would add several MB.
    assert large_rss - small_rss < 3, f"{large_rss - small_rss:.1f} MB more for a {size_mb:.0f} MB trace"
