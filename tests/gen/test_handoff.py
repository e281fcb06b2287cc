"""Hand-off files (fusesoc/, ipxact/, vivado/, constraints/) of census_640x480,
checked with the tools that read them: FuseSoC's CAPI2 parser, xmllint against the
IEEE 1685-2014 schema, tclsh (Vivado commands recorded, not run), FuseSoC's sim
flow running a cocotb bench under Icarus. The expectations come from the resolved
config and the catalog, not from the generators; the cores' sim targets are held
to the bench list tb/run.py runs (tb/benches.json)."""
import json
import os
import re
import shutil
import subprocess
import sys

import pytest

from conftest import ROOT, pypi_dir, pypi_env, repo_config, run

CONFIG = "configs/census_640x480.yaml"
SCHEMA = os.path.join(ROOT, "third_party", "ipxact-1685-2014", "index.xsd")
STUB = os.path.join(ROOT, "tests", "gen", "tcl_stub.tcl")


@pytest.fixture(scope="module")
def out(tmp_path_factory):
    d = tmp_path_factory.mktemp("handoff") / "census"
    r = run("-m", "gen", CONFIG, "-o", str(d))
    assert r.returncode == 0, r.stderr
    return d


@pytest.fixture(scope="module")
def config(catalog):
    return repo_config(CONFIG, catalog)


def hls(config):
    return [c for c in config["components"] if c["kind"] == "hls"]


def fusesoc_env():
    return pypi_env("STEREOVP_PYDEPS", "pydeps", "fusesoc")


def test_fusesoc_parses_every_core(out, config):
    env = fusesoc_env()
    if env is None:
        pytest.skip("fusesoc not installed (run.sh installs it into build/pydeps)")
    cores = sorted(str(p) for p in (out / "fusesoc").glob("*.core"))
    r = subprocess.run([sys.executable, os.path.join(ROOT, "tests", "gen", "fusesoc_probe.py"), *cores],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    info = json.loads(r.stdout)
    plat = config["platform"]["name"]
    assert set(info) == {f"stereovp:{plat}:{c['name']}:1.0" for c in hls(config)} | {f"stereovp:{plat}:pl_top:1.0"}
    rtl = out / "fusesoc"
    benches = json.loads((out / "tb" / "benches.json").read_text())
    package = sorted(f"stereovp_tb/{p.name}" for p in (out / "tb" / "stereovp_tb").glob("*.py"))
    for comp in hls(config):
        targets = info[f"stereovp:{plat}:{comp['name']}:1.0"]
        assert {t: targets[t]["tool"] for t in ("lint", "synth")} == {"lint": "verilator", "synth": "vivado"}
        assert targets["lint"]["toplevel"] == comp["type"]
        assert targets["synth"]["parameters"]["MAX_WIDTH"] == comp["max_width"]
        assert targets["synth"]["parameters"]["LATENCY"] == comp["latency"]
        # sim: edalize's sim flow runs the instance's cocotb bench on the DUT tb/run.py
        # builds (same toplevel, sources and parameters), at run.py's timescale.
        sim, bench = targets["sim"], benches[comp["name"]]
        assert sim["flow"] == "sim" and sim["flow_options"]["tool"] == "icarus"
        assert sim["flow_options"]["cocotb_module"] == bench["test_module"]
        assert sim["flow_options"]["timescale"] == "1ns/1ps"
        assert sim["toplevel"] == bench["toplevel"] == comp["type"]
        assert sim["parameters"] == bench["parameters"] == targets["synth"]["parameters"]
        assert [f for f, t, _ in sim["files"] if t == "verilogSource"] == [f"../{f}" for f in bench["sources"]]
        # The bench module and its package land in the work root, where vvp runs.
        copied = {to: f for f, t, to in sim["files"] if t == "user"}
        assert copied == {n: f"../tb/{n}" for n in [f"{bench['test_module']}.py"] + package}
        assert all((rtl / f).resolve().is_file() for f, _, _ in sim["files"]), sim["files"]
    top = info[f"stereovp:{plat}:pl_top:1.0"]["synth"]
    assert ("../constraints/clocks.xdc", "xdc") in [(f, t) for f, t, _ in top["files"]]
    listed = [f"../rtl/{f}" for f in (out / "rtl" / "files.f").read_text().split()]
    assert [f for f, t, _ in top["files"] if t == "verilogSource"] == listed


def fusesoc_cocotb_env():
    """FuseSoC and cocotb importable, cocotb-config on PATH and GPI_USERS set as
    docs/generator.md tells a user to (edalize 0.6.8 predates cocotb 2.1's
    GPI_USERS); None when a piece is missing."""
    fs, cc = fusesoc_env(), pypi_env("STEREOVP_PYCOCOTB", "pycocotb", "cocotbext")
    if fs is None or cc is None or shutil.which("iverilog") is None:
        return None
    env = dict(fs)
    paths = [p for e in (fs, cc) for p in e.get("PYTHONPATH", "").split(os.pathsep) if p]
    env["PYTHONPATH"] = os.pathsep.join(dict.fromkeys(paths))
    bin_dir = os.path.join(pypi_dir("STEREOVP_PYCOCOTB", "pycocotb"), "bin")
    env["PATH"] = os.pathsep.join([bin_dir, env.get("PATH", "")])
    if shutil.which("cocotb-config", path=env["PATH"]) is None:
        return None
    config = lambda arg: subprocess.run(["cocotb-config", arg], capture_output=True, text=True, env=env,
                                        check=True).stdout.strip()
    env["GPI_USERS"] = f"{config('--libpython')};{config('--pygpi-entry-point')}"
    return env


def fusesoc_sim(cores_root, name, build_root, env):
    """`fusesoc run --target sim NAME:1.0`: its result, the work root edalize ran vvp
    in (BUILD_ROOT/<name, sanitised>/sim) and the build's name there."""
    r = subprocess.run([sys.executable, "-m", "fusesoc.main", "--cores-root", str(cores_root), "run",
                        "--build-root", str(build_root), "--target", "sim", name],
                       capture_output=True, text=True, env=env, cwd=build_root.parent, timeout=300)
    sanitised = f"{name.replace(':', '_')}_1.0"
    return r, build_root / sanitised / "sim", sanitised


def junit_counts(path):
    """(tests, failures + errors) of a JUnit file, as cocotb writes results.xml."""
    import xml.etree.ElementTree as ET
    tests = failed = 0
    for suite in ET.parse(path).getroot().iter("testsuite"):
        tests += int(suite.get("tests", 0))
        failed += int(suite.get("failures", 0)) + int(suite.get("errors", 0))
    return tests, failed


def test_fusesoc_sim_target_runs_the_bench(out, config, tmp_path):
    """`fusesoc run --target sim` of hamming (D = 64, 48-bit codes; test_cocotb.py runs
    its bench at D = 15 only): edalize builds the core's RTL with Icarus at the
    instance's parameters and runs the cocotb bench tb/run.py runs; cocotb's
    results.xml says it passed. vvp exits 0 whatever the verdict, so the same run with
    one output's tlast broken must leave a failure there."""
    env = fusesoc_cocotb_env()
    if env is None:
        pytest.skip("fusesoc, cocotb/cocotbext-axi, cocotb-config or iverilog not installed "
                    "(run.sh installs them into build/pydeps and build/pycocotb)")
    comp = next(c for c in hls(config) if c["name"] == "hamming")
    name = f"stereovp:{config['platform']['name']}:hamming"
    r, work, build = fusesoc_sim(out / "fusesoc", name, tmp_path / "build", env)
    assert r.returncode == 0, r.stdout[-4000:] + r.stderr[-4000:]
    assert junit_counts(work / "results.xml") == (1, 0), r.stdout[-4000:]
    assert re.search(r"hamming_test\.control_and_streams +PASS", r.stdout), r.stdout[-4000:]
    # The bench run is the generated one, on the instance's DUT at its parameters.
    assert (work / "hamming_test.py").read_text() == (out / "tb" / "hamming_test.py").read_text()
    scr = (work / f"{build}.scr").read_text()
    for key in ("max_width", "max_height", "max_disparity", "census_bits", "latency"):
        assert f"+parameter+{comp['type']}.{key.upper()}={comp[key]}\n" in scr, scr
    assert (comp["max_disparity"], comp["census_bits"]) == (64, 48)
    assert (work / "timescale.v").read_text().strip() == "`timescale 1ns/1ps"

    broken = tmp_path / "broken"
    shutil.copytree(out, broken)
    rtl = broken / "rtl" / f"{comp['type']}.v"
    text = rtl.read_text()
    line = re.search(r"assign m_axis_disp_rl_tlast = .*;", text)[0]
    rtl.write_text(text.replace(line, "assign m_axis_disp_rl_tlast = 1'b0;"))
    r, work, _ = fusesoc_sim(broken / "fusesoc", name, tmp_path / "broken_build", env)
    assert r.returncode == 0 and junit_counts(work / "results.xml") == (1, 1), r.stdout[-4000:]
    assert "m_axis_disp_rl beat" in r.stdout, r.stdout[-4000:]


def verilog_ports(text, module):
    body = re.search(rf"module\s+{module}\b.*?\);", text, re.S)[0]
    return {m[2]: m[1] for m in re.finditer(r"\b(input|output)\s+wire\s+(?:\[[^\]]*\]\s*)?(\w+)", body)}


@pytest.mark.skipif(shutil.which("xmllint") is None, reason="xmllint (libxml2-utils) not installed")
def test_ipxact_validates_and_matches_catalog_and_rtl(out, config, catalog, tmp_path):
    import xml.etree.ElementTree as ET
    ns = {"i": "http://www.accellera.org/XMLSchema/IPXACT/1685-2014"}
    types = sorted({c["type"] for c in hls(config)})
    files = [str(out / "ipxact" / t / "component.xml") for t in types]
    r = subprocess.run(["xmllint", "--noout", "--schema", SCHEMA, *files], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    for t, path in zip(types, files):
        root = ET.parse(path).getroot()
        regs = {r.find("i:name", ns).text: r for r in root.iterfind(".//i:register", ns)}
        window = catalog.get(t).register_windows()[0]
        assert set(regs) == {reg.name for reg in window.registers}
        for reg in window.registers:
            el = regs[reg.name]
            assert int(el.find("i:addressOffset", ns).text[2:], 16) == reg.offset
            got = {f.find("i:name", ns).text: (int(f.find("i:bitOffset", ns).text), int(f.find("i:bitWidth", ns).text),
                                               int(f.find(".//i:value", ns).text[2:], 16))
                   for f in el.iterfind("i:field", ns)}
            assert got == {f.name: (f.lsb, f.width, (reg.reset & f.mask) >> f.lsb) for f in reg.fields}, reg.name
        ports = {p.find("i:name", ns).text: p.find(".//i:direction", ns).text + "put"
                 for p in root.iterfind(".//i:model/i:ports/i:port", ns)}
        assert ports == verilog_ports((out / "rtl" / f"{t}.v").read_text(), t), t
        buses = {b.find("i:name", ns).text for b in root.iterfind(".//i:busInterface", ns)}
        assert {"s_axi_control"} | {s.name for s in catalog.get(t).streams} <= buses
    # The schema check is real: a misspelt element fails it.
    bad = tmp_path / "bad.xml"
    bad.write_text(open(files[0]).read().replace("<ipxact:bitOffset>", "<ipxact:bitOfset>", 1)
                   .replace("</ipxact:bitOffset>", "</ipxact:bitOfset>", 1))
    assert subprocess.run(["xmllint", "--noout", "--schema", SCHEMA, str(bad)], capture_output=True).returncode != 0


def tcl_calls(path):
    r = subprocess.run(["tclsh", STUB, str(path)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    return r.stdout.splitlines()


@pytest.mark.skipif(shutil.which("tclsh") is None, reason="tclsh (tcl) not installed")
def test_vivado_script_builds_the_config(out, config, catalog):
    lines = tcl_calls(out / "vivado" / "build_bd.tcl")
    calls = "\n".join(lines)
    comps = {c["name"]: c for c in config["components"]}
    for c in hls(config):
        assert f"CALL create_bd_cell -type ip -vlnv stereovp:hls:{c['type']}:1.0 {c['name']}" in lines
        assert f"CONFIG.LATENCY {c['latency']}" in calls and f"CALL connect_bd_net ps/pl_clk0 {c['name']}/ap_clk" in lines
        assert f"-offset 0x{c['base']:08X} -range 0x10000 -target_address_space ps/Data " \
               f"{c['name']}/s_axi_control/Reg" in calls
    for t in {c["type"] for c in hls(config)}:
        for reg in catalog.get(t).register_windows()[0].registers:
            assert f"CALL ipx::add_register {reg.name} " in calls
    dmas = [c for c in config["components"] if c["type"] == "axi_dma"]
    for d in dmas:
        i = lines.index(f"CALL create_bd_cell -type ip -vlnv xilinx.com:ip:axi_dma {d['name']}")
        props = lines[i + 2]
        for key, value in (("c_include_sg", 0), ("c_m_axi_mm2s_data_width", d["data_width"]),
                           ("c_m_axis_mm2s_tdata_width", d["stream_width"]), ("c_sg_length_width", d["length_width"]),
                           ("c_mm2s_burst_size", d["max_burst"])):
            assert f"CONFIG.{key} {value}" in props, (key, props)
        assert f"-target_address_space {d['name']}/Data_MM2S ps/SAXIGP{2 + int(d['port'][2:])}/" \
               f"HP{d['port'][2:]}_DDR_LOW" in calls
    # Every stream of the config: source to sink, through one FIFO of at least its depth.
    edges = {}
    for line in lines:
        m = re.match(r"CALL connect_bd_intf_net (\S+) (\S+)$", line)
        if m:
            edges[m[1]] = m[2]
    for s in config["streams"]:
        pin = lambda inst, port: f"{inst}/{port.upper() if comps[inst]['kind'] == 'dma' else port}"
        src, dst = pin(s["from_instance"], s["from_port"]), pin(s["to_instance"], s["to_port"])
        fifo = edges[src].split("/")[0]
        assert edges[src] == f"{fifo}/S_AXIS" and edges[f"{fifo}/M_AXIS"] == dst, s
        depth = int(re.search(rf"CONFIG.FIFO_DEPTH (\d+) .*{fifo}$", calls, re.M)[1])
        assert depth >= s["depth"]
    # Interrupts: GIC SPI 121-128 on pl_ps_irq0, 136-143 on pl_ps_irq1; the rest is said.
    for c in hls(config) + dmas:
        for line, irq in ((k, v) for k, v in c["irqs"].items() if not k.startswith("_")):
            pin = f"{c['name']}/interrupt" if c["kind"] == "hls" else f"{c['name']}/{line}_introut"
            group = next((g for g, first in ((0, 121), (1, 136)) if first <= irq < first + 8), None)
            if group is not None:
                assert f"CALL connect_bd_net {pin} irq_concat{group}/In{irq - (121, 136)[group]}" in lines
            else:
                assert f"WARNING: {pin} uses GIC ID {irq}" in calls
    # census_640x480's eleven interrupts need both lines, and every one of them has a bit.
    assert "CALL connect_bd_net irq_concat0/dout ps/pl_ps_irq0" in lines
    assert "CALL connect_bd_net irq_concat1/dout ps/pl_ps_irq1" in lines
    assert "WARNING" not in calls
    assert "CONFIG.PSU__CRL_APB__PL0_REF_CTRL__FREQMHZ 100" in calls
    assert "CONFIG.PSU__CRL_APB__PL1_REF_CTRL__FREQMHZ 250" in calls


@pytest.mark.skipif(shutil.which("tclsh") is None, reason="tclsh (tcl) not installed")
def test_xdc_constrains_the_block_clock(out, config):
    lines = tcl_calls(out / "constraints" / "clocks.xdc")
    period = 1e9 / hls(config)[0]["clock"]
    assert f"CALL create_clock -name clk_100mhz -period {period:.3f} clk_100mhz" in lines
    # One domain: nothing to declare asynchronous.
    assert [line for line in lines if line.startswith("CALL create_clock")] == \
        [f"CALL create_clock -name clk_100mhz -period {period:.3f} clk_100mhz"]
    assert not any(line.startswith(("CALL set_clock_groups", "CALL set_bus_skew")) for line in lines)
