"""Block catalog: the shipped entries load, register facts, every catalog error kind."""
import glob
import os

import pytest

from conftest import ROOT

from gen import catalog as cat
from gen.errors import GenError
from gen.resources import bram18k

BAD = sorted(glob.glob(os.path.join(os.path.dirname(__file__), "bad_catalog", "*")))


def reg(block, name, window=0):
    return next(r for r in block.register_windows()[window].registers if r.name == name)


def test_shipped_catalog_types(catalog):
    files = {os.path.splitext(f)[0] for f in os.listdir(os.path.join(ROOT, "gen", "blocks")) if f.endswith(".yaml")}
    assert {b.type for b in catalog} == files
    assert {"ddr4", "sram", "cadence_uart", "gic400", "axi_dma", "mean_filter", "census_transform",
            "hamming_correlation", "lr_check", "median_filter", "xsobel_prefilter", "remap", "rectify_map",
            "stereo_bm", "sgbm"} <= files


def test_every_hls_block_has_a_latency_parameter(catalog):
    """The catalog formula is the default of a per-instance key (an HLS report's figure)."""
    for block in catalog:
        if block.kind == "hls":
            spec = block.params["latency"]
            assert spec["type"] == "int" and spec["min"] == 0
            assert spec.get("default_expr", spec.get("default")) == (block.latency or 1)


def test_uart_registers(catalog):
    uart = catalog.get("cadence_uart")
    cr = reg(uart, "CR")
    assert (cr.offset, cr.reset) == (0x00, 0x128)
    assert reg(uart, "BAUDGEN").reset == 0x28B and reg(uart, "TXWM").offset == 0x44
    # UG1087: 14 interrupt sources, RXTRIG (bit 0) .. RBRK (bit 13).
    assert reg(uart, "ISR").spec_masks()["w1c"] == 0x3FFF
    assert reg(uart, "IER").spec_masks()["wo"] == 0x3FFF
    assert uart.register_windows()[0].reserved == "error"


def test_gic_two_windows(catalog):
    gic = catalog.get("gic400")
    names = [gic.namespace(w) for w in gic.register_windows()]
    assert names == ["gic400_distributor", "gic400_cpu_interface"]
    prio = reg(gic, "IPRIORITYR")
    assert (prio.offset, prio.count, prio.stride) == (0x400, 48, 4)
    assert reg(gic, "ISENABLER").spec_masks()["w1s"] == 0xFFFFFFFF
    assert reg(gic, "IIDR").reset == 0x0200143B
    # IHI 0048B 4.1.2: reserved offsets and unimplemented IDs are RAZ/WI in both windows.
    assert [w.reserved for w in gic.register_windows()] == ["raz_wi", "raz_wi"]
    assert reg(gic, "TYPER").reset == 0xFC05


def test_hls_layout(catalog):
    lr = catalog.get("lr_check")
    ctrl = reg(lr, "CTRL")
    assert ctrl.reset == 0x4
    m = ctrl.spec_masks()
    assert (m["rw"], m["rc"]) == (0x81, 0x2)
    assert reg(lr, "ISR").spec_masks()["tow"] == 0x3
    # Same-cycle precedence (issue 16): the events AP_DONE (rc), AP_IDLE and AP_READY (ro) and
    # the ISR bits (tow) are hardware first; AP_START and AUTO_RESTART (rw) software first.
    assert (m["hw_first"], reg(lr, "ISR").spec_masks()["hw_first"], reg(lr, "GIE").spec_masks()["hw_first"]) == (
        0x2 | 0x4 | 0x8, 0x3, 0x0)
    assert [(r.name, r.offset) for r in lr.register_windows()[0].registers][4:] == [
        ("WIDTH", 0x10), ("HEIGHT", 0x18), ("DELTA", 0x20), ("MAX_DISPARITY", 0x28)]
    # The run-time range resets to the instance's synthesised max_disparity (catalog default 64).
    maxd = reg(lr, "MAX_DISPARITY")
    assert (maxd.reset_param, maxd.reset) == ("max_disparity", 64)
    assert (reg(catalog.get("hamming_correlation"), "MAX_DISPARITY").offset, reg(lr, "DELTA").reset_param) == (0x20, "")


@pytest.mark.parametrize("access,precedence,hw_first", [
    ("rc", "", True), ("tow", "", True), ("w1c", "", True), ("ro", "", True),
    ("rw", "", False), ("w1s", "", False), ("wo", "", False), ("rc", "sw", False), ("rw", "hw", True)])
def test_field_precedence_defaults_and_overrides(access, precedence, hw_first):
    assert cat.Field("F", 0, 0, access, "", precedence).hw_first is hw_first


def test_dma_registers(catalog):
    dma = catalog.get("axi_dma")
    sr = reg(dma, "S2MM_DMASR")
    assert sr.offset == 0x34 and sr.spec_masks()["w1c"] == 0x7000
    assert sr.spec_masks()["hw_first"] & 0x7000 == 0x7000
    assert reg(dma, "S2MM_LENGTH").offset == 0x58
    # PG021: DMACR resets to 0x00010002 (bit 1 reads as 1), reserved offsets read 0 with OKAY.
    assert reg(dma, "MM2S_DMACR").reset == 0x00010002 and reg(dma, "MM2S_DMACR").mask("ro") == 0x2
    assert dma.register_windows()[0].reserved == "raz_wi"
    assert dma.derived == [("LENGTH_MASK", "(1 << length_width) - 1", dma.derived[0][2])]


def test_an_entry_gives_an_inherited_parameter_its_own_default(catalog):
    """xf's matchers take NDISP/PU (and SGBM 2 NDISP/PU) cycles a pixel: their ii defaults say so."""
    bm, sgbm = catalog.get("stereo_bm"), catalog.get("sgbm")
    assert bm.params["ii"]["default_expr"] == "ndisp // parallel_units"
    assert bm.params["ii"]["min"] == 1 and "max" in bm.params["ii"]
    assert sgbm.params["ii"]["default_expr"] == "2 * ndisp // parallel_units"
    assert "default_expr" not in catalog.get("mean_filter").params["ii"]


def test_line_buffers_count_identical_memories(catalog):
    """An HLS array partitioned per row is `count` memories: xf's SGBM is 205 BRAM18K at 1080p."""
    from gen.resources import estimate
    sgbm = catalog.get("sgbm")
    params = {n: s.get("default") for n, s in sgbm.params.items()}
    params.update(max_width=1920, ndisp=64, parallel_units=32, directions=4)
    est = estimate(sgbm, params)
    assert [(b["name"], b["count"], b["bram18k"]) for b in est["line_buffers"]] == [
        ("census_lines", 10, 10), ("path_costs", 192, 192), ("path_minima", 3, 3)]
    assert est["bram18k"] == 205 and est["dsp"] == 141


@pytest.mark.parametrize("rows,depth,bits,expected", [
    (2, 640, 8, 1), (6, 640, 8, 3), (2, 1920, 8, 2), (1, 512, 36, 1), (4, 1920, 8, 4)])
def test_bram18k_aspect_ratios(rows, depth, bits, expected):
    assert bram18k(rows, depth, bits) == expected


@pytest.mark.parametrize("case", BAD, ids=[os.path.basename(c) for c in BAD])
def test_bad_catalog(case):
    path = glob.glob(os.path.join(case, "*.yaml"))[0]
    rel = os.path.relpath(path)
    expected = [f"{rel}:{l[len('# expect: '):]}" for l in open(path).read().splitlines()
                if l.startswith("# expect: ")]
    with pytest.raises(GenError) as info:
        cat.load(case)
    assert [str(d) for d in info.value.diagnostics] == expected


@pytest.mark.parametrize("width,height,memory,count,bram", [
    # 3 x 32 x (16 x 64 - 120) = 86,784 neurons of 50 bits: 85 x 3 RAMB18 in 1Kx18.
    (64, 32, "auto", 1, 255), (64, 32, "ddr", 0, 0), (64, 32, "bram", 1, 255),
    # 250 x 250: 2,910,000 neurons, 8,526 RAMB18 > 2 x 912: DDR.
    (250, 250, "auto", 0, 0)])
def test_spiking_stereo_places_its_state_by_size(catalog, width, height, memory, count, bram):
    from gen.resources import estimate
    snn = catalog.get("spiking_stereo")
    params = {n: s.get("default") for n, s in snn.params.items()}
    params.update(max_width=width, max_height=height, state_memory=memory)
    est = estimate(snn, params)
    (state,) = est["line_buffers"]
    assert state["depth"] == 3 * height * (16 * width - 15 * 16 // 2) and state["bits"] == 50
    assert (state["count"], est["bram18k"]) == (count, bram)


def test_expressions_compare_enums_and_count_ram18():
    from gen import expr
    assert expr.evaluate("1 if m == 'ddr' else 0", {"m": "ddr"}) == 1
    assert expr.evaluate("m != 'ddr'", {"m": "bram"}) is True
    assert expr.evaluate("bram18k(86784, 50)", {}) == bram18k(1, 86784, 50) == 255
    assert expr.to_cxx("m == 'ddr'", lambda n: f"p.{n}") == '((catalog::num(p.m) == std::string("ddr")))'
    with pytest.raises(expr.ExprError):
        expr.to_verilog("m == 'ddr'")
