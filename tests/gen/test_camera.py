"""The generator's outputs for a camera-fed config (configs/crossb_camera_640x480.yaml:
two camera_input instances, off chip, streaming into the cross-based blocks): pl_top's
camera input ports and asynchronous FIFOs, soc.h's camera registers, and the Vivado block
design's external camera ports, checked against the resolved config and the catalog,
not against what the generators print. Its RTL lints with every config's in test_rtl.py."""
import os
import re
import shutil
import subprocess

import pytest

from conftest import ROOT, repo_config

CONFIG = "configs/crossb_camera_640x480.yaml"
STUB = os.path.join(ROOT, "tests", "gen", "tcl_stub.tcl")


@pytest.fixture(scope="module")
def out(generated):
    return generated["crossb_camera_640x480"]


@pytest.fixture(scope="module")
def config(catalog):
    return repo_config(CONFIG, catalog)


def cameras(config):
    return [c for c in config["components"] if c["type"] == "camera_input"]


def camera_streams(config):
    """(stream index, stream, camera, sink) of every stream a camera sends."""
    comps = {c["name"]: c for c in config["components"]}
    return [(i, s, comps[s["from_instance"]], comps[s["to_instance"]]) for i, s in enumerate(config["streams"])
            if comps[s["from_instance"]]["type"] == "camera_input"]


def clk(hz):
    """pl_top's clock pin of a whole-MHz domain (docs/generator.md: clk_<MHz>mhz)."""
    assert hz % 1_000_000 == 0
    return f"clk_{hz // 1_000_000}mhz"


def pow2(n):
    return 1 << (n - 1).bit_length()


def test_the_config_is_two_cameras_at_20mhz_into_a_100mhz_pipeline(config):
    # What the other tests derive their expectations from, stated once.
    assert [c["name"] for c in cameras(config)] == ["cam_left", "cam_right"]
    assert [(s["depth"], cam["clock"], sink["clock"]) for _, s, cam, sink in camera_streams(config)] == \
        [(64, 20_000_000, 100_000_000)] * 2


def test_pl_top_takes_each_camera_stream_through_an_async_fifo(out, config):
    text = (out / "rtl" / "pl_top.v").read_text()
    ports = dict((name, direction) for direction, name in
                 re.findall(r"^\s*(input|output)\s+wire\s+(?:\[[^\]]+\]\s+)?(\w+)", text, re.M))
    widths = {n: int(msb) + 1 for msb, n in re.findall(r"^\s*input\s+wire\s+\[(\d+):0\]\s+(\w+)", text, re.M)}
    for i, s, cam, sink in camera_streams(config):
        port = f"{cam['name']}_{s['from_port']}"
        # An input stream port on the camera's clock: data, valid, last and user in, ready out.
        for sig in ("tdata", "tvalid", "tlast", "tuser"):
            assert ports[f"{port}_{sig}"] == "input", (port, sig)
        assert ports[f"{port}_tready"] == "output"
        assert widths[f"{port}_tdata"] == s["width"]
        assert f"// {port}: from {s['from']}, {clk(cam['clock'])}" in text
        assert ports[clk(cam["clock"])] == "input"
        # The asynchronous FIFO: the config's depth rounded up to a power of two (64 is one, and
        # above the FIFOs' minimum), the stream's width, written on the camera's clock, read on
        # the block's.
        m = re.search(rf"^    stereovp_axis_async_fifo #\(\.DEPTH\((\d+)\), \.WIDTH\((\d+)\)\) u_fifo_st{i} \((.*?)\);",
                      text, re.M | re.S)
        assert m, f"stream {i} has no asynchronous FIFO"
        assert (int(m[1]), int(m[2])) == (pow2(s["depth"]), s["width"])
        conn = m[3]
        assert f".s_clk({clk(cam['clock'])})" in conn and f".m_clk({clk(sink['clock'])})" in conn
        assert f".s_axis_tdata({port}_tdata)" in conn and f".s_axis_tready({port}_tready)" in conn
    # The cameras' register windows are not pl_top's (the receiver is off chip, like the DMA).
    for cam in cameras(config):
        assert f"{cam['base'] >> 16:04X}" not in re.findall(r"aw_addr\[31:16\] == 16'h(\w+)", text)


def test_soc_h_has_the_camera_registers(out, config, catalog):
    text = (out / "include" / "soc.h").read_text()
    defines = dict(re.findall(r"^#define (\w+) (0x[0-9A-F]+|\d+)u", text, re.M))
    window = catalog.get("camera_input").register_windows()[0]
    assert window.c_prefix == "CAMIN"
    for reg in window.registers:
        assert int(defines[f"CAMIN_{reg.name}_OFFSET"], 0) == reg.offset, reg.name
        for f in reg.fields:
            mask = ((1 << f.width) - 1) << f.lsb
            assert int(defines[f"CAMIN_{reg.name}_{f.name}_MASK"], 0) == mask, (reg.name, f.name)
            assert int(defines[f"CAMIN_{reg.name}_{f.name}_SHIFT"], 0) == f.lsb, (reg.name, f.name)
    for cam in cameras(config):
        inst = cam["name"].upper()
        assert int(defines[f"SOC_{inst}_BASE"], 0) == cam["base"]
        assert int(defines[f"SOC_{inst}_WIDTH"], 0) == cam["width"]
        assert int(defines[f"SOC_{inst}_HEIGHT"], 0) == cam["height"]


@pytest.mark.skipif(shutil.which("tclsh") is None, reason="tclsh (tcl) not installed")
def test_vivado_block_design_takes_the_cameras_in_through_external_ports(out, config):
    r = subprocess.run(["tclsh", STUB, str(out / "vivado" / "build_bd.tcl")], capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    # Every net ends on something the script created: a cell's pin or an external port.
    cells = {line.split()[-1] for line in lines if line.startswith("CALL create_bd_cell")}
    ports = {line.split()[-1] for line in lines if line.startswith(("CALL create_bd_port", "CALL create_bd_intf_port"))}
    for line in lines:
        if line.startswith(("CALL connect_bd_net", "CALL connect_bd_intf_net")):
            for end in line.split()[2:]:
                assert end in ports or end.split("/")[0] in cells, line
    assert not any(c.startswith("cam_") for c in cells), "a camera is off chip, no cell"
    comps = {c["name"]: c for c in config["components"]}
    pl_clocks = {}
    for m in re.finditer(r"CONFIG\.PSU__CRL_APB__PL(\d)_REF_CTRL__FREQMHZ (\d+)", "\n".join(lines)):
        pl_clocks[int(m[2]) * 1_000_000] = f"ps/pl_clk{m[1]}"
    for i, s, cam, sink in camera_streams(config):
        port, clock = f"{cam['name']}_{s['from_port']}", f"{cam['name']}_clk"
        fifo = f"fifo_st{i}"
        assert f"CALL create_bd_port -dir I -type clk -freq_hz {cam['clock']} {clock}" in lines
        assert f"CALL create_bd_intf_port -mode Slave -vlnv xilinx.com:interface:axis_rtl:1.0 {port}" in lines
        props = f"CONFIG.FREQ_HZ {cam['clock']} CONFIG.TDATA_NUM_BYTES {s['width'] // 8}"
        assert any(line.startswith(f"CALL set_property -dict {{{props} ") and line.endswith(port) for line in lines)
        # Into an independent-clock FIFO (Vivado's smallest is 16) of the stream's depth: the camera's clock
        # and its own reset on the write side, the block's PL clock on the read side.
        assert f"CALL set_property -dict {{CONFIG.FIFO_DEPTH {max(16, pow2(s['depth']))} CONFIG.TDATA_NUM_BYTES " \
               f"{s['width'] // 8} CONFIG.IS_ACLK_ASYNC 1}} {fifo}" in lines
        assert f"CALL connect_bd_intf_net {port} {fifo}/S_AXIS" in lines
        assert f"CALL connect_bd_intf_net {fifo}/M_AXIS {sink['name']}/{s['to_port']}" in lines
        assert f"CALL connect_bd_net {clock} {fifo}/s_axis_aclk" in lines
        assert f"CALL connect_bd_net {clock} rst_{cam['name']}/slowest_sync_clk" in lines
        assert f"CALL connect_bd_net rst_{cam['name']}/peripheral_aresetn {fifo}/s_axis_aresetn" in lines
        assert f"CALL connect_bd_net {pl_clocks[sink['clock']]} {fifo}/m_axis_aclk" in lines
    # The receivers' register windows: external AXI4-Lite ports at the config's addresses.
    calls = "\n".join(lines)
    for cam in cameras(config):
        region = cam["regions"][0]
        assert f"-offset 0x{region['base']:08X} -range 0x{region['size']:X} -target_address_space ps/Data " \
               f"{cam['name']}_s_axi/Reg" in calls
        assert re.search(rf"CALL connect_bd_intf_net smc_\w+/M\d\d_AXI {cam['name']}_s_axi$", calls, re.M)
    assert comps["dma_out"]["kind"] == "dma" and "WARNING" not in calls
