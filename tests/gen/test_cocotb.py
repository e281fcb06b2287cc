"""The generated cocotb benches (tb/ of an output), run the way a user runs them:
`python3 tb/run.py NAME...` with Icarus, cocotb and cocotbext-axi (PyPI, run.sh
installs them into build/pycocotb). Every register file of every config, every hls
type (all_blocks) and the census pipeline's instances at their parameters; and a
register file broken on purpose, which the bench must reject; the stream FIFOs of
tests/configs/two_clocks.yaml, the asynchronous ones between two unrelated clocks."""
import json
import re
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import pytest

from conftest import pypi_env


@pytest.fixture(scope="module")
def env():
    e = pypi_env("STEREOVP_PYCOCOTB", "pycocotb", "cocotbext")
    if e is None or shutil.which("iverilog") is None:
        pytest.skip("cocotb/cocotbext-axi or iverilog not installed (run.sh installs them into build/pycocotb)")
    return e


def benches(outdir):
    return json.loads((outdir / "tb" / "benches.json").read_text())


def run_benches(outdir, names, env):
    """tb/run.py NAME...: its exit status and output."""
    r = subprocess.run([sys.executable, str(outdir / "tb" / "run.py"), *names], capture_output=True, text=True,
                       env=env, cwd=outdir, timeout=900)
    return r.returncode, r.stdout + r.stderr


def run_all(jobs, env):
    """(outdir, [names], extra arguments) jobs, two at a time; every bench must
    print PASS. Returns the outputs."""
    def one(job):
        outdir, names, extra = (*job, [])[:3]
        return names, *run_benches(outdir, names + extra, env)

    outs = []
    with ThreadPoolExecutor(max_workers=2) as pool:
        for names, rc, out in pool.map(one, jobs):
            verdicts = re.findall(r"^(PASS|FAIL) (\S+)$", out, re.M)
            assert rc == 0 and verdicts == [("PASS", n) for n in names], out[-6000:]
            outs.append(out)
    return outs


def halves(outdir, names):
    return [(outdir, names[i::2]) for i in range(2) if names[i::2]]


def test_every_register_file(generated, env):
    """Each register file once (the configs share most): reset values and access
    semantics of every element against the catalog, then the same-cycle precedence
    of a hardware set/clear and a bus read or write."""
    seen, jobs = set(), []
    for outdir in generated.values():
        names = [n for n, b in benches(outdir).items() if b["kind"] == "regs" and n not in seen]
        seen.update(names)
        jobs += halves(outdir, names)
    assert "axi_dma_regs" in seen and "census_transform_regs" in seen
    run_all(jobs, env)


def test_every_block_type(generated, catalog, env):
    """One instance of every hls type: ap_ctrl_hs, interrupts, framing, latency,
    random gaps and back-pressure, AP_DONE of back-to-back frames."""
    outdir = generated["all_blocks"]
    names = [n for n, b in benches(outdir).items() if b["kind"] == "block"]
    assert sorted(benches(outdir)[n]["toplevel"] for n in names) == sorted(b.type for b in catalog if b.kind == "hls")
    run_all(halves(outdir, names), env)


def test_census_pipeline_instances(generated, env):
    """The census pipeline's instances at the parameters of pipeline_small, one per
    distinct (type, parameters): mean_l and mean_r are the same bench."""
    outdir = generated["pipeline_small"]
    distinct = {}
    for n, b in sorted(benches(outdir).items()):
        if b["kind"] == "block":
            distinct.setdefault((b["toplevel"], json.dumps(b["parameters"], sort_keys=True)), n)
    names = sorted(distinct.values())
    assert sorted(t for t, _ in distinct) == \
        ["census_transform", "hamming_correlation", "lr_check", "mean_filter", "median_filter"]
    run_all(halves(outdir, names), env)


def test_bench_rejects_a_w1c_bit_made_rw(generated, env, tmp_path):
    """MM2S_DMASR's w1c interrupt bits (IOC, Dly, Err: 0x7000) stored as written
    instead: the bench must fail, naming the register's offset."""
    outdir = tmp_path / "out"
    shutil.copytree(generated["pipeline_small"], outdir)
    rtl = outdir / "rtl" / "axi_dma_regs.v"
    text = rtl.read_text()
    line = re.search(r"wire \[31:0\] r_MM2S_DMASR_hw_bus = .*\n.*\n", text)[0]
    broken = line.replace("32'h00000000 & wmask)) | (wbits & 32'h00000000)", "32'h00007000 & wmask)) | (wbits & 32'h00007000)") \
                 .replace("& ~(wbits & 32'h00007000)", "& ~(wbits & 32'h00000000)")
    assert broken != line
    rtl.write_text(text.replace(line, broken))
    rc, out = run_benches(outdir, ["axi_dma_regs"], env)
    assert rc == 1 and re.search(r"^FAIL axi_dma_regs$", out, re.M), out[-4000:]
    assert "read 0x4:" in out, out[-4000:]


def test_run_script_names_an_unknown_bench(generated, env):
    rc, out = run_benches(generated["pipeline_small"], ["no_such_bench"], env)
    assert rc == 2 and "no bench no_such_bench" in out


def test_monitor_rejects_data_that_changes_under_back_pressure(generated, env, tmp_path):
    """mean_filter's output word made to depend on tready: while VALID waits for
    READY the payload differs from the one taken, which the passive AXI4-Stream
    monitor must report (the second frame has random back-pressure)."""
    outdir = tmp_path / "out"
    shutil.copytree(generated["pipeline_small"], outdir)
    rtl = outdir / "rtl" / "mean_filter.v"
    text = rtl.read_text()
    line = "assign m_axis_tdata = last_word[0 +: 8];"
    assert line in text
    rtl.write_text(text.replace(line, "assign m_axis_tdata = last_word[0 +: 8] ^ {7'd0, m_axis_tready};"))
    rc, out = run_benches(outdir, ["mean_l"], env)
    assert rc == 1 and re.search(r"^FAIL mean_l$", out, re.M), out[-4000:]
    assert "m_axis: payload changed while VALID && !READY" in out, out[-4000:]


# Half periods in ps: 100 MHz and 73.3 MHz (13.642 ns), two clocks with no common
# edge pattern (the config's own 100 and 150 MHz meet every 20 ns).
FAST, SLOW = 5000, 6821
N = 1000


def fifo_args(depth, p_valid, p_ready, seed, s_half=FAST, m_half=FAST, **extra):
    sets = dict(depth=depth, p_valid=p_valid, p_ready=p_ready, seed=seed, s_half_ps=s_half, m_half_ps=m_half,
                beats=N, **extra)
    return [a for k, v in sets.items() for a in ("--set", f"{k}={json.dumps(v)}")]


def test_sync_fifo_under_back_pressure(generated, env):
    """Random tvalid/tready: every beat once and in order, never more than DEPTH inside,
    exactly DEPTH taken while the consumer stalls, one beat per clock when both are ready
    (fifo_st0: a stereovp_axis_fifo of pl_top, rebuilt at each DEPTH)."""
    outdir = generated["two_clocks"]
    assert benches(outdir)["fifo_st0"]["toplevel"] == "stereovp_axis_fifo"
    run_all([(outdir, ["fifo_st0"], fifo_args(*case))
             for case in ((16, 50, 50, 1), (2, 90, 30, 2), (5, 30, 90, 3), (16, 95, 95, 4))], env)


def test_async_fifo_between_unrelated_clocks(generated, env):
    """100 MHz and 73.3 MHz both ways: order and count kept under random stalls, DEPTH + 1
    beats (DEPTH words and the output register) taken while the consumer stalls, the slower
    side moves a beat every cycle when both are ready, and every step of either Gray
    pointer changes exactly one bit (N steps each)."""
    outdir = generated["two_clocks"]
    assert benches(outdir)["fifo_st2"]["toplevel"] == "stereovp_axis_async_fifo"
    cases = [(d, v, r, seed, s, m) for s, m in ((FAST, SLOW), (SLOW, FAST))
             for d, v, r, seed in ((8, 50, 50, 5), (16, 80, 35, 6), (8, 35, 80, 7))]
    for out in run_all([(outdir, ["fifo_st2"], fifo_args(*case)) for case in cases], env):
        assert f"gray_steps {2 * N} " in out, out[-4000:]


def test_async_fifo_below_the_minimum_depth_does_not_keep_up(generated, env):
    """Why pl_top's asynchronous FIFOs have at least 8 words: at 4 the pointer round trip
    through the synchronisers stalls a full-rate producer (still without losing a beat)."""
    from gen.generators.pl_top import ASYNC_MIN_DEPTH
    out, = run_all([(generated["two_clocks"], ["fifo_st2"], fifo_args(4, 70, 40, 8, SLOW, FAST, full_rate=False))],
                   env)
    assert int(re.search(r"push_bubbles (\d+)", out)[1]) > 0
    assert ASYNC_MIN_DEPTH == 8
