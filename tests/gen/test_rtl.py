"""Generated RTL with real tools: verilator lint, iverilog, Icarus benches of the window
generator and the PL top's decoder, Yosys BRAM count. The generated cocotb benches
of the register files and blocks run in test_cocotb.py."""
import os
import re
import shutil
import subprocess
from concurrent.futures import ThreadPoolExecutor

import pytest

import icarus_tb
from conftest import CONFIG_NAMES, CONFIGS

from gen import expr
from gen.generators.rtl import regs_model, skeleton_model
from gen.resources import estimate
from gen.tb_lib.regmodel import Element

need = pytest.mark.skipif(not all(shutil.which(t) for t in ("verilator", "iverilog", "vvp")),
                          reason="verilator/iverilog not installed")


def rtl_files(outdir):
    rtl = outdir / "rtl"
    return [str(rtl / f) for f in (rtl / "files.f").read_text().split()]


def modules(outdir):
    return [os.path.basename(f)[:-2] for f in rtl_files(outdir)]


@need
@pytest.mark.parametrize("config", CONFIG_NAMES)
def test_verilator_lint_clean(generated, config):
    files = rtl_files(generated[config])

    def lint(module):
        r = subprocess.run(["verilator", "--lint-only", "-Wall", "--top-module", module, *files],
                           capture_output=True, text=True)
        return module, r.returncode, r.stderr

    with ThreadPoolExecutor(max_workers=2) as pool:
        for module, rc, err in pool.map(lint, modules(generated[config])):
            assert rc == 0 and "%Warning" not in err, f"{module}:\n{err}"


@need
@pytest.mark.parametrize("config", CONFIG_NAMES)
def test_iverilog_compiles(generated, config, tmp_path):
    r = subprocess.run(["iverilog", "-g2005", "-Wall", "-o", str(tmp_path / "a.vvp"),
                        *rtl_files(generated[config])], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "warning" not in r.stderr.lower(), r.stderr


def test_same_cycle_cases_of_the_hls_control_registers(catalog):
    """The races found on the bus (issue 16 item 5), as the model states them."""
    model = regs_model(catalog.get("mean_filter"), catalog.get("mean_filter").register_windows()[0])
    el = {e["reg"]: e for e in model["elements"]}
    ctrl = Element(el["CTRL"])
    ctrl.v = 0x0                                   # running
    assert ctrl.same_cycle("rd", hw_set=0x2, hw_clr=0) == 0x0   # AP_DONE set as CTRL is read
    assert ctrl.read() & 0x2                      # ... is not lost: the next read sees it
    ctrl.v = 0x0
    ctrl.same_cycle("wr", hw_set=0, hw_clr=0x1, data=0x1)      # AP_START written as hardware clears it
    assert ctrl.read() & 0x1
    isr = Element(el["ISR"])
    isr.v = 0x1
    isr.same_cycle("wr", hw_set=0x1, hw_clr=0, data=0x1)       # toggled off as hardware sets it
    assert isr.read() == 0x1


def hls_instances(generated, catalog):
    """One resolved instance of every hls type (from the all_blocks config)."""
    from gen.config import load_config
    cfg = load_config(str(generated["all_blocks"]) + ".yaml", catalog=catalog)
    seen, result = set(), []
    for comp in cfg["components"]:
        if comp["kind"] == "hls" and comp["type"] not in seen:
            seen.add(comp["type"])
            result.append(comp)
    return result


@need
@pytest.mark.parametrize("k,width,height", [(3, 7, 6), (5, 9, 7), (7, 10, 8)])
def test_window_generator_matches_python_model(generated, tmp_path, k, width, height):
    rtl = generated["pipeline_small"] / "rtl"
    src = [str(rtl / "stereovp_window.v"), str(rtl / "stereovp_line_buffer.v")]
    out = icarus_tb.run_icarus(str(tmp_path), src, icarus_tb.window_testbench(k, 8, 16, width, height, frames=1))
    seen = []
    for line in out.splitlines():
        m = re.match(r"W (\d+) (\d+) (\d) ([0-9a-fx]+)", line)
        if m:
            seen.append((int(m[1]), int(m[2]), int(m[3]), m[4]))
    assert [(x, y) for x, y, _, _ in seen] == [(x, y) for y in range(height) for x in range(width)]
    got = [(x, y, int(w, 16)) for x, y, c, w in seen if c]
    assert got == icarus_tb.window_model(k, 8, width, height, frames=1)


@need
@pytest.mark.parametrize("config,bus", [("pipeline_small", "100mhz"), ("two_clocks", "100mhz"),
                                        ("two_clocks", "150mhz")])
def test_pl_top_decodes_register_windows(generated, catalog, tmp_path, config, bus):
    """One domain's AXI4-Lite slave, on its clock while the other domain's runs at
    73.3 MHz: its blocks' windows answer (AP_IDLE, WIDTH read-back, SLVERR inside a
    window), every other address, the other domain's windows included, is DECERR."""
    from gen.config import load_config
    src = CONFIGS[CONFIG_NAMES.index(config)]
    cfg = load_config(src, catalog=catalog)
    hz = {"100mhz": 100_000_000, "150mhz": 150_000_000}[bus]
    mine = [c for c in cfg["components"] if c["kind"] == "hls" and c["clock"] == hz]
    others = [c for c in cfg["components"] if c["kind"] == "hls" and c["clock"] != hz]
    outdir = generated[config]
    top = (outdir / "rtl" / "pl_top.v").read_text()
    ports = re.findall(r"^\s*(input|output)\s+wire\s+(?:\[[^\]]+\]\s+)?(\w+)", top, re.M)
    axi = f"s_axi_{bus}_"
    conns = []
    for direction, name in ports:
        if name.startswith(axi):
            conns.append(f".{name}({name[len(axi):]})")
        elif name.startswith("clk_"):
            conns.append(f".{name}({'clk' if name == f'clk_{bus}' else 'other_clk'})")
        elif name.startswith("rst_"):
            conns.append(f".{name}(rstn)")
        elif direction == "input":
            conns.append(f".{name}({'1' if name.endswith(('_tready', '_bready', '_rready')) else '0'})")
        else:
            conns.append(f".{name}()")
    ops = []
    for c in mine[:3]:
        base = c["base"]
        ops += [f"rd(32'h{base:08X}, 32'h4, 2'd0);",
                f"wr(32'h{base + 0x10:08X}, 32'h12345, 4'hF, 2'd0);",
                f"rd(32'h{base + 0x10:08X}, 32'h2345, 2'd0);",
                f"rd(32'h{base + 0x400:08X}, 32'h0, 2'd2);"]
        if c["type"] == "lr_check":
            ops.append(f"rd(32'h{base + 0x20:08X}, 32'h1, 2'd0);")     # DELTA's reset value
    for c in others[:2] + [{"base": 0xB0000000}]:
        ops += [f"rd(32'h{c['base']:08X}, 32'h0, 2'd3);", f"wr(32'h{c['base']:08X}, 32'h1, 4'hF, 2'd3);"]
    assert mine and (others or config == "pipeline_small")
    tb = f"""`timescale 1ps/1ps
module tb;
    reg clk = 0, other_clk = 0, rstn = 0;
    always #{5000 if bus == "100mhz" else 3333} clk = !clk;
    always #6821 other_clk = !other_clk;
{icarus_tb.master_tasks(32)}
    pl_top dut ({', '.join(conns)});
    initial begin
        repeat (4) @(negedge other_clk);
        rstn = 1;
        {chr(10).join(ops)}
        if (errors == 0) $display("PASS");
        $finish;
    end
endmodule
"""
    out = icarus_tb.run_icarus(str(tmp_path), rtl_files(outdir), tb)
    assert out.strip().endswith("PASS"), out


def yosys_bram(files, module, params, workdir):
    """Block RAMs after synth_xilinx's memory mapping; the fine and LUT mapping
    steps after it (ABC: most of the time) do not change them."""
    chparam = " ".join(f"-set {k.upper()} {v}" for k, v in params.items())
    script = (f"read_verilog {' '.join(files)}; chparam {chparam} {module}; "
              f"synth_xilinx -flatten -top {module} -run :map_ffram; tee -o {workdir}/stat.txt stat")
    subprocess.run(["yosys", "-q", "-p", script], check=True, capture_output=True, text=True, timeout=300)
    stat = open(f"{workdir}/stat.txt").read()
    count = lambda cell: int((re.search(rf"{cell}\s+(\d+)", stat) or [0, 0])[1])
    return count("RAMB18E1") + 2 * count("RAMB36E1")


@pytest.mark.skipif(shutil.which("yosys") is None, reason="yosys not installed")
def test_yosys_infers_estimated_bram(generated, catalog, tmp_path):
    """Each block skeleton, at one small configuration, synthesises to the estimated BRAM18K."""
    files = rtl_files(generated["all_blocks"])

    def one(comp):
        block = catalog.get(comp["type"])
        model = skeleton_model(block)
        params = {p["param"]: comp[p["param"]] for p in model["params"]}
        work = tmp_path / comp["name"]
        work.mkdir()
        # A memory the placeholder only names (placed by an enum: spiking_stereo's
        # neuron state) is estimated but not in the skeleton.
        est = estimate(block, comp)
        unplaced = sum(b["bram18k"] for b in est["line_buffers"] if b["name"] in model["unplaced_memories"])
        return comp["name"], yosys_bram(files, comp["type"], params, work), est["bram18k"] - unplaced

    # Plus one full-HD case where the buffer needs several primitives (RAMB36 pairs).
    mean = catalog.get("mean_filter")
    big = {n: s.get("default") for n, s in mean.params.items()}
    big.update(name="mean_1080p_5x5", type="mean_filter", max_width=1920, window=5)
    big["latency"] = expr.evaluate(mean.params["latency"]["default_expr"], big)
    with ThreadPoolExecutor(max_workers=2) as pool:
        for name, got, want in pool.map(one, hls_instances(generated, catalog) + [big]):
            assert got == want, f"{name}: yosys {got} BRAM18K, estimate {want}"


def test_resources_json(generated):
    import json
    report = json.loads((generated["pipeline_small"] / "resources.json").read_text())
    by_name = {r["name"]: r for r in report["instances"]}
    assert by_name["mean_l"]["line_buffers"][0]["rows"] == 2
    assert by_name["census_l"]["bram18k"] == 1       # 4 rows x 64 x 8 bit = 64 x 32 -> one RAMB18
    assert report["total"]["bram18k"] == sum(r["bram18k"] for r in report["instances"])
    text = (generated["pipeline_small"] / "docs" / "memory_map.md").read_text()
    assert "| `0xA0100000` | `0xA010FFFF` |" in text and "AP_START [0] rw" in text
