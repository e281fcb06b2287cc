"""pl_top of a config with two clock domains: its FIFOs, clock pins, per-domain
AXI4-Lite slaves and constraints, linted by Verilator, elaborated by Yosys. The
FIFOs' generated cocotb benches run in test_cocotb.py."""
import os
import re
import shutil
import subprocess

import pytest

from conftest import ROOT, run

CONFIG = "tests/configs/two_clocks.yaml"
STUB = os.path.join(ROOT, "tests", "gen", "tcl_stub.tcl")


@pytest.fixture(scope="module")
def two(tmp_path_factory):
    d = tmp_path_factory.mktemp("two_clocks") / "out"
    r = run("-m", "gen", CONFIG, "-o", str(d))
    assert r.returncode == 0, r.stderr
    return d


def rtl_files(outdir):
    return [str(outdir / "rtl" / f) for f in (outdir / "rtl" / "files.f").read_text().split()]


def instances(text):
    """(module, instance name, connection text) of every instance in pl_top."""
    return re.findall(r"^    (\w+) #\((.*?)\) (u_\w+) \((.*?)\);", text, re.M | re.S)


def test_pl_top_has_a_clock_reset_and_slave_per_domain(two):
    text = (two / "rtl" / "pl_top.v").read_text()
    ports = re.findall(r"^\s*(?:input|output)\s+wire\s+(?:\[[^\]]+\]\s+)?(\w+)", text, re.M)
    assert [p for p in ports if p.startswith(("clk_", "rst_"))] == \
        ["clk_100mhz", "rst_100mhz_n", "clk_150mhz", "rst_150mhz_n"]
    assert "s_axi_100mhz_awaddr" in ports and "s_axi_150mhz_araddr" in ports
    by_name = {name: (module, conn) for module, _, name, conn in instances(text)}
    # The config: mean_* at 100 MHz, the rest at 150 MHz.
    for inst in ("mean_l", "mean_r"):
        assert f".ap_clk(clk_100mhz), .ap_rst_n(rst_100mhz_n)" in by_name[f"u_{inst}"][1]
        assert "axil_100mhz_aw_addr" in by_name[f"u_{inst}"][1]
    for inst in ("census_l", "census_r", "corr", "lrc", "median"):
        assert f".ap_clk(clk_150mhz), .ap_rst_n(rst_150mhz_n)" in by_name[f"u_{inst}"][1]
        assert "axil_150mhz_aw_addr" in by_name[f"u_{inst}"][1]
    fifos = {name: module for module, _, name, _ in instances(text) if "fifo" in module}
    # streams 0..9 of the config: 2, 3 and 9 cross (depth 10 -> 16), 8 is depth 0 (a wire).
    assert fifos == {"u_fifo_st0": "stereovp_axis_fifo", "u_fifo_st1": "stereovp_axis_fifo",
                     "u_fifo_st2": "stereovp_axis_async_fifo", "u_fifo_st3": "stereovp_axis_async_fifo",
                     "u_fifo_st4": "stereovp_axis_fifo", "u_fifo_st5": "stereovp_axis_fifo",
                     "u_fifo_st6": "stereovp_axis_fifo", "u_fifo_st7": "stereovp_axis_fifo",
                     "u_fifo_st9": "stereovp_axis_async_fifo"}
    params = {name: p for module, p, name, _ in instances(text) if "fifo" in module}
    assert params["u_fifo_st2"] == ".DEPTH(16), .WIDTH(8)" and params["u_fifo_st4"] == ".DEPTH(16), .WIDTH(64)"
    conn = {name: c for _, _, name, c in instances(text)}
    assert ".s_clk(clk_100mhz), .s_rst_n(rst_100mhz_n), .m_clk(clk_150mhz), .m_rst_n(rst_150mhz_n)" in conn["u_fifo_st2"]
    assert ".s_clk(clk_150mhz), .s_rst_n(rst_150mhz_n), .m_clk(clk_100mhz), .m_rst_n(rst_100mhz_n)" in conn["u_fifo_st9"]
    assert ".m_axis_tdata(dma0_s_axis_s2mm_tdata)" in conn["u_fifo_st9"]
    assert ".s_axis_disp_rl_tdata(st7_m_tdata)" in conn["u_lrc"]
    assert ".m_axis_tdata(st8_tdata)" in conn["u_lrc"] and ".s_axis_tdata(st8_tdata)" in conn["u_median"]
    doc = (two / "docs" / "memory_map.md").read_text()
    assert "| mean_l.m_axis | census_l.s_axis | 8 | 10 | asynchronous FIFO clk_100mhz -> clk_150mhz, 16 beats " \
           "(depth 10 rounded up to a power of two) |" in doc
    assert "| lrc.m_axis | median.s_axis | 8 | 0 | wire (depth 0) |" in doc


@pytest.mark.skipif(shutil.which("verilator") is None, reason="verilator not installed")
def test_two_domain_pl_top_lints_clean(two):
    r = subprocess.run(["verilator", "--lint-only", "-Wall", "--top-module", "pl_top", *rtl_files(two)],
                       capture_output=True, text=True)
    assert r.returncode == 0 and "%Warning" not in r.stderr, r.stderr


@pytest.mark.skipif(shutil.which("yosys") is None, reason="yosys not installed")
def test_two_domain_pl_top_elaborates_in_yosys(two, tmp_path):
    script = f"read_verilog {' '.join(rtl_files(two))}; hierarchy -check -top pl_top; proc; check -assert"
    r = subprocess.run(["yosys", "-q", "-p", script], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr + r.stdout


@pytest.mark.skipif(shutil.which("tclsh") is None, reason="tclsh (tcl) not installed")
def test_xdc_has_a_clock_per_domain_and_async_groups(two):
    r = subprocess.run(["tclsh", STUB, str(two / "constraints" / "clocks.xdc")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert "CALL create_clock -name clk_100mhz -period 10.000 clk_100mhz" in lines
    assert "CALL create_clock -name clk_150mhz -period 6.667 clk_150mhz" in lines
    assert "CALL set_clock_groups -asynchronous -group clk_100mhz -group clk_150mhz" in lines
    # Each asynchronous FIFO's two Gray crossings, bounded by the destination's period.
    assert "CALL set_bus_skew -from {u_fifo_st2/wgray_reg[*]} -to {u_fifo_st2/wgray_m1_reg[*]} 6.667" in lines
    assert "CALL set_bus_skew -from {u_fifo_st9/rgray_reg[*]} -to {u_fifo_st9/rgray_s1_reg[*]} 6.667" in lines
    assert sum(line.startswith("CALL set_bus_skew") for line in lines) == 6
    # The synchronisers those names refer to, marked for Vivado's placer.
    text = (two / "rtl" / "stereovp_axis_async_fifo.v").read_text()
    assert '(* ASYNC_REG = "TRUE" *) reg [AW:0] rgray_s1, rgray_s2;' in text
    assert '(* ASYNC_REG = "TRUE" *) reg [AW:0] wgray_m1, wgray_m2;' in text


@pytest.mark.skipif(shutil.which("tclsh") is None, reason="tclsh (tcl) not installed")
def test_vivado_script_clocks_each_domain(two):
    r = subprocess.run(["tclsh", STUB, str(two / "vivado" / "build_bd.tcl")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    calls = "\n".join(lines)
    # Block-design domains, first use first: the DMAs' 100 MHz, hp0's 250 MHz, the back end's 150 MHz.
    assert "CONFIG.PSU__CRL_APB__PL2_REF_CTRL__FREQMHZ 150" in calls
    assert "CALL connect_bd_net ps/pl_clk0 mean_l/ap_clk" in lines
    assert "CALL connect_bd_net ps/pl_clk2 census_l/ap_clk" in lines
    assert "CALL connect_bd_net rst_150mhz/peripheral_aresetn median/ap_rst_n" in lines
    # The register SmartConnect has a clock input for each domain of its slaves.
    assert "CALL set_property -dict {CONFIG.NUM_SI 1 CONFIG.NUM_MI 9 CONFIG.NUM_CLKS 2} smc_m_axi_hpm0_fpd" in lines
    assert "CALL connect_bd_net ps/pl_clk0 smc_m_axi_hpm0_fpd/aclk" in lines
    assert "CALL connect_bd_net ps/pl_clk2 smc_m_axi_hpm0_fpd/aclk1" in lines
    # The cross-domain streams get independent-clock FIFOs, the depth-0 stream within a domain none.
    assert "CALL set_property -dict {CONFIG.FIFO_DEPTH 16 CONFIG.TDATA_NUM_BYTES 1 CONFIG.IS_ACLK_ASYNC 1} fifo_st2" in lines
    assert "CALL connect_bd_net ps/pl_clk2 fifo_st2/m_axis_aclk" in lines
    assert "CALL set_property -dict {CONFIG.FIFO_DEPTH 16 CONFIG.TDATA_NUM_BYTES 1 CONFIG.IS_ACLK_ASYNC 0} fifo_st0" in lines
    assert "fifo_st8" not in calls and "CALL connect_bd_intf_net lrc/m_axis median/s_axis" in lines
