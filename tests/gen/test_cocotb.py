"""The generated cocotb benches (tb/ of an output), run the way a user runs them:
`python3 tb/run.py NAME...` with Icarus, cocotb and cocotbext-axi (PyPI, run.sh
installs them into build/pycocotb). Every register file of every config, every hls
type (all_blocks) and the census pipeline's instances at their parameters; and a
register file broken on purpose, which the bench must reject."""
import json
import os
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
    """(outdir, [names]) jobs, two at a time; every bench must print PASS."""
    def one(job):
        outdir, names = job
        return names, *run_benches(outdir, names, env)

    with ThreadPoolExecutor(max_workers=2) as pool:
        for names, rc, out in pool.map(one, jobs):
            verdicts = re.findall(r"^(PASS|FAIL) (\S+)$", out, re.M)
            assert rc == 0 and verdicts == [("PASS", n) for n in names], out[-6000:]


def halves(outdir, names):
    return [(outdir, names[i::2]) for i in range(2) if names[i::2]]


def test_every_register_file(generated, env):
    """Each register file once (the configs share most): reset values and access
    semantics of every element against the catalog, then the same-cycle precedence
    of a hardware set/clear and a bus read or write."""
    seen, jobs = set(), []
    for outdir in generated.values():
        names = [n for n, b in benches(outdir).items() if b["toplevel"] == n and n not in seen]
        seen.update(names)
        jobs += halves(outdir, names)
    assert "axi_dma_regs" in seen and "census_transform_regs" in seen
    run_all(jobs, env)


def test_every_block_type(generated, catalog, env):
    """One instance of every hls type: ap_ctrl_hs, interrupts, framing, latency,
    random gaps and back-pressure, AP_DONE of back-to-back frames."""
    outdir = generated["all_blocks"]
    names = [n for n, b in benches(outdir).items() if b["toplevel"] != n]
    assert sorted(benches(outdir)[n]["toplevel"] for n in names) == sorted(b.type for b in catalog if b.kind == "hls")
    run_all(halves(outdir, names), env)


def test_census_pipeline_instances(generated, env):
    """The census pipeline's instances at the parameters of pipeline_small, one per
    distinct (type, parameters): mean_l and mean_r are the same bench."""
    outdir = generated["pipeline_small"]
    distinct = {}
    for n, b in sorted(benches(outdir).items()):
        if b["toplevel"] != n:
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
